#pragma once
// A 64-bit digest of what an assembly is: the assembly file's text and every block's name,
// dimensions, faces, object, motion class and coordinates. Solver and daemon exchange it in their
// HELLO messages so both know they loaded the same grids.
#include <cstdint>
#include <string>

#include "suggar_like/assembly.hpp"

namespace towtank::connectivity {

std::uint64_t assembly_digest(const Assembly& assembly);
std::string digest_text(std::uint64_t digest);  // 16 hex digits

}  // namespace towtank::connectivity
