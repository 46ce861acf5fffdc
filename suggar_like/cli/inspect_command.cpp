#include <iostream>

#include "shared/error.hpp"
#include "suggar_like/assembly_report.hpp"
#include "suggar_like/cli/commands.hpp"

namespace towtank::connectivity::cli {

void add_inspect_command(CLI::App& app, int& status) {
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("inspect", "per-grid counts, fringe depth, weight and donor-size ranges of a DCI file");
  cmd->add_option("dci", *file, "a DCI file written by assemble or the daemon")->required();
  cmd->add_flag("--json", *json, "print JSON instead of a table");
  cmd->callback([file, json, &status] {
    try {
      const DomainConnectivity d = read_dci(*file);
      const auto grids = report_grids(d);
      if (*json) {
        std::cout << report_json(d, grids);
      } else {
        std::cout << *file << ": step " << d.step << ", iteration " << d.iteration << ", " << d.receptors.size()
                  << " receptors, " << d.orphans.size() << " orphans" << (d.pressure ? ", free surface conformed" : "") << "\n"
                  << report_table(grids) << orphan_list(d);
      }
      status = 0;
    } catch (const InputError& e) {
      std::cerr << "suggar_like inspect: " << e.what() << "\n";
      status = 1;
    }
  });
}

}  // namespace towtank::connectivity::cli
