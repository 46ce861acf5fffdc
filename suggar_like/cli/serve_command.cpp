#include <cstdlib>
#include <iostream>

#include "shared/error.hpp"
#include "shared/logging.hpp"
#include "suggar_like/cli/commands.hpp"
#include "suggar_like/daemon.hpp"

namespace towtank::connectivity::cli {

void add_serve_command(CLI::App& app, int& status) {
  auto o = std::make_shared<ServeOptions>();
  auto log_file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("serve", "run as the connectivity daemon beside towtank (FIFOs in --run-dir)");
  cmd->add_option("assembly", o->assembly, "the assembly file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--run-dir", o->run_dir, "the run directory the solver uses too")->required();
  cmd->add_option("--connect-timeout", o->connect_timeout, "seconds to wait for the solver")->check(CLI::PositiveNumber);
  cmd->add_option("--idle-timeout", o->idle_timeout, "seconds to wait between requests")->check(CLI::PositiveNumber);
  cmd->add_option("--log", *log_file, "also log to this file");
  cmd->add_option("--debug-delay", o->debug_delay, "seconds added to every assembly (for fault tests)");
  cmd->callback([o, log_file, &status] {
    try {
      logging::init_console(std::getenv("TOWTANK_DEBUG") ? spdlog::level::debug : spdlog::level::info);
      if (!log_file->empty()) logging::add_run_log(*log_file, spdlog::level::info);
      status = serve(*o);
    } catch (const std::exception& e) {
      std::cerr << "suggar_like serve: " << e.what() << "\n";
      status = 1;
    }
  });
}

}  // namespace towtank::connectivity::cli
