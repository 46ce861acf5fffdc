#pragma once
// Wall forces on overlapping walls (issue 6, item 4): the weights of connectivity::wall_weights
// (each piece of an object's surface counts once, on the first of its grids' wall faces that covers
// it) as a factor per boundary face of the solver's mesh, for wall_force.
#include <string>
#include <vector>

#include "solver/mesh/dual_mesh.hpp"
#include "solver/overset/overset_nodes.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::overset {

struct OverlappingWalls {
  std::vector<double> face_weight;      // per mesh.boundary_faces(); empty when no wall overlaps another
  std::vector<std::string> overlapped;  // the wall faces whose weights are not all 1 ("grid.k_min")
};

// The assembly's grids are the mesh's blocks, in order (assembly_blocks). `role`, when given, the
// connectivity's node roles: panels with a hole corner neither count nor cover (wall_weights).
template <int D>
OverlappingWalls overlapping_walls(const connectivity::Assembly& assembly, const DualMesh<D>& mesh, const std::vector<NodeRole>* role = nullptr);

}  // namespace towtank::overset
