#pragma once
// The flow sections of a case file for the 2D solver (docs/flow-solver.md): boundary conditions
// by name on the sides of the grid, solver settings, and line samples along grid lines.
#include <array>

#include "shared/config_schema.hpp"
#include "solver/flow/incompressible_flow_2d.hpp"

namespace towtank {

config::SectionSpec boundary_spec();  // one `boundaries:` entry
config::SectionSpec solver_spec();    // the `solver:` section
config::SectionSpec sample_spec();    // one `samples:` entry
config::SectionSpec forces_spec();    // the `forces:` section
config::SectionSpec probe_spec();     // one `probes:` entry
// The sides a `forces:` section counts (imin, imax, jmin, jmax).
std::array<bool, 4> force_walls(const config::Section& forces);

// Conditions for the four sides (imin, imax, jmin, jmax); sides not listed are no-slip walls.
std::array<BoundaryCondition2d, 4> boundary_conditions(const config::Section& c);
FlowOptions2d flow_options(const config::Section& c);

}  // namespace towtank
