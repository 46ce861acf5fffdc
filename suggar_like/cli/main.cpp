// suggar_like: the overset domain-connectivity process of towtank.
//   suggar_like assemble ASSEMBLY.yaml --dci OUT.h5 [--vtk DIR] [--accept-orphans]
//   suggar_like inspect OUT.h5 [--json]
//   suggar_like bench [--points N]
//   suggar_like serve ASSEMBLY.yaml --run-dir DIR     the daemon beside towtank (docs/protocol.md)
//   suggar_like --print-schema            the documented assembly-file schema
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <iostream>

#include "shared/error.hpp"
#include "suggar_like/assembly_file.hpp"
#include "suggar_like/cli/commands.hpp"

int main(int argc, char** argv) {
  // Large arrays (grids, DCI, search state) are allocated again at every assembly; keep freed
  // memory in the heap instead of returning it to the kernel, so that re-allocations do not pay
  // for fresh pages (page faults cost much on virtual machines).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  using namespace towtank::connectivity;
  CLI::App app("suggar_like: overset domain connectivity (hole cutting, donor search, fringes) for towtank");
  bool print_schema = false;
  app.add_flag("--print-schema", print_schema, "print the documented assembly-file schema and exit");
  int status = 0;
  cli::add_assemble_command(app, status);
  cli::add_inspect_command(app, status);
  cli::add_bench_command(app, status);
  cli::add_serve_command(app, status);
  try {
    app.parse(argc, argv);
    if (print_schema) {
      std::cout << towtank::config::describe(assembly_schema());
      return 0;
    }
    if (app.get_subcommands().empty()) {
      std::cerr << app.help();
      return 1;
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const towtank::InputError& e) {
    std::cerr << "suggar_like: " << e.what() << "\n";
    return 1;
  }
  return status;
}
