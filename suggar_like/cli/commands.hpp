#pragma once
// The subcommands of suggar_like (docs/connectivity.md).
#include <CLI/CLI.hpp>

namespace towtank::connectivity::cli {

void add_assemble_command(CLI::App& app, int& status);
void add_inspect_command(CLI::App& app, int& status);
void add_bench_command(CLI::App& app, int& status);
void add_serve_command(CLI::App& app, int& status);

}  // namespace towtank::connectivity::cli
