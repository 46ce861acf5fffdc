// towtank: the numerical towing tank's solver executable. Subcommands:
//   towtank grid info|to-vtk|make ...   the grid tool
//   towtank case check CASE.yaml        check a case file
//   towtank prepare CASE.yaml           build, check and write the grids of a case
//   towtank motions CASE.yaml           integrate the case's bodies (no flow yet)
//   towtank waves CASE.yaml             record the case's incident waves at probes
//   towtank run CASE.yaml               the flow solver (2D, one block, for now)
//   towtank drive ASSEMBLY.yaml         a prescribed motion through the connectivity daemon
//   towtank --print-schema              the documented case-file schema
// Exit status: 0 success, 1 the work found a problem (bad cells), 2 bad input or usage.
#include <CLI/CLI.hpp>
#include <malloc.h>
#include <spdlog/spdlog.h>

#include <functional>
#include <iostream>

#include "shared/config_schema.hpp"
#include "shared/error.hpp"
#include "shared/logging.hpp"
#include "solver/case_schema.hpp"
#include "solver/cli/drive_command.hpp"
#include "solver/cli/grid_commands.hpp"
#include "solver/cli/motion_commands.hpp"
#include "solver/cli/run_command.hpp"
#include "solver/parallel/mpi_session.hpp"
#include "solver/cli/prepare_command.hpp"

int main(int argc, char** argv) {
  // Large arrays (grids, DCI, search state) are allocated again at every assembly; keep freed
  // memory in the heap instead of returning it to the kernel, so that re-allocations do not pay
  // for fresh pages (page faults cost much on virtual machines).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  using namespace towtank;
  CLI::App app{"towtank — a numerical towing tank: RANS/DES on overset grids for ships that move"};
  app.set_version_flag("--version", std::string("towtank ") + TOWTANK_VERSION);
  bool print_schema = false;
  std::string log_level = "info";
  app.add_flag("--print-schema", print_schema, "print the documented case-file schema and exit");
  app.add_option("--log-level", log_level, "console level: trace, debug, info, warn, error")->capture_default_str();
  std::function<int()> run;
  add_grid_commands(app, run);
  add_case_commands(app, run);
  add_motion_commands(app, run);
  add_run_command(app, run);
  add_drive_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  int rank = 0;
  try {
    logging::init_console(logging::parse_level(log_level));
    if (print_schema) {
      std::cout << "# towtank case file schema: key: type, default — doc\n" << config::describe(case_schema());
      return 0;
    }
    if (!run) {
      std::cout << app.help();
      return 2;
    }
    MpiSession mpi(&argc, &argv);
    // Under mpirun, rank 0 speaks for all (every rank reads the same case and fails the same way);
    // the others print only errors.
    rank = mpi.rank();
    if (rank > 0) logging::init_console(spdlog::level::err);
    return run();
  } catch (const InputError& e) {
    if (rank == 0) spdlog::error("{}", e.what());  // every rank read the same input
    return 2;
  } catch (const std::exception& e) {
    spdlog::critical("internal error: {} (please report it with the command that caused it)", e.what());
    return 3;
  }
}
