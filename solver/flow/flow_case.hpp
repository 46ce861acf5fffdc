#pragma once
// The flow sections of a case file (docs/flow-solver.md): boundary conditions by name on the
// sides of the grid, solver settings, line samples and probes, for 2D and 3D grids.
#include <vector>

#include "shared/config_schema.hpp"
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

config::SectionSpec boundary_spec();  // one `boundaries:` entry
config::SectionSpec solver_spec();    // the `solver:` section
config::SectionSpec sample_spec();    // one `samples:` entry
config::SectionSpec forces_spec();    // the `forces:` section
config::SectionSpec probe_spec();     // one `probes:` entry
// The patches a `forces:` section counts, per patch of the mesh.
template <int D>
std::vector<bool> force_walls(const config::Section& forces, const DualMesh<D>& mesh);

// The periodic pairs of the `boundaries:` entries of type periodic, among the named blocks of a
// grid of `dimension` 2 or 3 (the mesh is built with them). A side and its partner may both be
// listed, naming each other.
std::vector<PeriodicPair> periodic_pairs(const config::Section& c, const std::vector<std::string>& blocks, int dimension);

// Conditions per patch of the mesh (2D per block); patches not listed are no-slip walls, those
// `overset` marks are overset sides. An entry naming an unknown block, a side joined to another
// block (an interface, a seam) or an overset side is refused with its file and line.
template <int D>
std::vector<BoundaryCondition<D>> boundary_conditions(const config::Section& c, const DualMesh<D>& mesh, const std::vector<bool>& overset = {});
FlowOptions flow_options(const config::Section& c);

// solver.corrector_pressure_tolerance when a time-accurate case leaves it out: two correctors
// leave a force error that lasts and grows with refinement on DFG 2D-3, and a count that changes
// with the phase gives the forces outliers (docs/flow-solver.md, known defect 11).
inline constexpr double kTimeAccurateCorrectorPressureTolerance = 1e-2;

}  // namespace towtank
