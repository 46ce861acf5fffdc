#include "solver/cli/run_context.hpp"

#include <mpi.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "shared/atomic_file.hpp"
#include "shared/error.hpp"
#include "shared/logging.hpp"
#include "solver/case_schema.hpp"

namespace towtank {

RunContext open_run(const std::string& case_file, const std::string& output_override) {
  RunContext r;
  {
    auto t = r.timers.scope("case file check");
    r.config = config::load_file(case_file, case_schema());
  }
  r.output = output_override.empty() ? std::filesystem::path(r.config.section("output").get_path("directory")) : std::filesystem::path(output_override);
  std::error_code ec;
  std::filesystem::create_directories(r.output, ec);
  if (ec || !std::filesystem::is_directory(r.output))
    throw InputError(r.output.string() + ": cannot create the output folder (" + (ec ? ec.message() : "a file of that name exists") +
                     "); give another with --output or output.directory");
  int initialised = 0, rank = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank > 0) return r;  // under mpirun, rank 0 keeps the run's log
  r.log = logging::add_run_log(r.output / "towtank.log", logging::parse_level(r.config.section("log").get_text("level")));
  spdlog::info("case '{}' ({}): output in {}", r.config.section("case").get_text("name"), case_file, r.output.string());
  return r;
}

double gravity_of(const config::Section& c, const std::string& needed_for) {
  const config::Section& flow = c.section("flow");
  if (!flow.has("froude")) flow.fail("froude", "the case needs a Froude number (flow: {froude: ...}) for " + needed_for);
  const double fr = flow.get_real("froude");
  return 1.0 / (fr * fr);
}

void truncate_history(const std::filesystem::path& csv, double last) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": the history of the interrupted run is missing; cannot continue it");
  std::string kept, line;
  std::getline(in, line);
  kept = line + "\n";
  while (std::getline(in, line))
    if (!line.empty() && std::stod(line.substr(0, line.find(','))) <= last + 1e-9) kept += line + "\n";
  in.close();
  write_file_atomically(csv, kept);
}

}  // namespace towtank
