#pragma once
// Assembly files (YAML, docs/assembly-files.md): objects, their grids, how each grid moves, what
// each face is, and the connectivity settings. Every key is declared in assembly_schema().
#include <string>

#include "shared/config_schema.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::connectivity {

const config::SectionSpec& assembly_schema();

// Reads, checks and loads the grids; InputError with file:line:column for every problem.
Assembly load_assembly(const std::string& file);

}  // namespace towtank::connectivity
