#pragma once
// What every case-running command starts with: the checked case file, its output folder and
// the run's log file there, and timers for the table at the end.
#include <filesystem>
#include <string>

#include "shared/config_schema.hpp"
#include "shared/timers.hpp"

namespace towtank {

struct RunContext {
  config::Section config;
  std::filesystem::path output;  // the case's output folder (or the --output override)
  std::filesystem::path log;
  Timers timers;
};

// Throws InputError (with file, line and column) when the case file is wrong.
RunContext open_run(const std::string& case_file, const std::string& output_override);

// 1/Fr^2 from flow.froude; fails naming the key when the case has no Froude number.
double gravity_of(const config::Section& c, const std::string& needed_for);

// Keeps the header and the rows whose first column (a time or a step) is at most `last` of a
// history an interrupted run wrote: the rows after its last checkpoint are written again by the
// restarted run. InputError when the file is missing.
void truncate_history(const std::filesystem::path& csv, double last);

}  // namespace towtank
