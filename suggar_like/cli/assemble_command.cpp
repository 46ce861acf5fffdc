#include <cstdio>
#include <iostream>

#include "shared/error.hpp"
#include "suggar_like/assembly_file.hpp"
#include "suggar_like/assembly_report.hpp"
#include "suggar_like/cli/commands.hpp"
#include "suggar_like/connectivity_engine.hpp"
#include "suggar_like/dci_vtk.hpp"

namespace towtank::connectivity::cli {
namespace {

struct AssembleOptions {
  std::string assembly, dci, vtk;
  bool accept_orphans = false;
};

int run_assemble(const AssembleOptions& o) {
  Assembly a = load_assembly(o.assembly);
  a.accept_orphans = a.accept_orphans || o.accept_orphans;
  ConnectivityEngine engine(a);
  const DomainConnectivity d = engine.assemble(grid_transforms(a));
  const AssemblyStats& s = engine.last_stats();
  write_dci(o.dci, d);
  std::cout << report_table(report_grids(d));
  std::printf("assembled in %.3f s (holes %.3f, search %.3f, decisions %.3f in %zu passes, weights %.3f); %zu searches\n",
              s.total_seconds, s.hole_cutting_seconds, s.search_seconds, s.decision_seconds, s.passes, s.weight_seconds,
              s.searches);
  std::cout << "DCI written to " << o.dci << "\n";
  if (!o.vtk.empty()) std::cout << "VTK written to " << write_dci_vtk(o.vtk, "assembly", a, d).string() << "\n";
  if (d.orphans.empty()) return 0;
  std::cerr << o.assembly << ": " << d.orphans.size() << " orphan points (receptors without a valid donor):\n" << orphan_list(d);
  std::cerr << "make the grids overlap more there (or refine the donor grid); --accept-orphans to accept them\n";
  return a.accept_orphans ? 0 : 2;
}

}  // namespace

void add_assemble_command(CLI::App& app, int& status) {
  auto o = std::make_shared<AssembleOptions>();
  CLI::App* cmd = app.add_subcommand("assemble", "hole cutting, donor search and fringes of an assembly; writes the DCI");
  cmd->add_option("assembly", o->assembly, "the assembly file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--dci", o->dci, "the HDF5 DCI file to write")->required();
  cmd->add_option("--vtk", o->vtk, "a folder for a ParaView view of the assembly");
  cmd->add_flag("--accept-orphans", o->accept_orphans, "exit 0 even when there are orphans (still listed)");
  cmd->callback([o, &status] {
    try {
      status = run_assemble(*o);
    } catch (const InputError& e) {
      std::cerr << "suggar_like assemble: " << e.what() << "\n";
      status = 1;
    }
  });
}

}  // namespace towtank::connectivity::cli
