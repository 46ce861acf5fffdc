#pragma once
// The domain connectivity of an overset assembly (shared/domain_connectivity.hpp: iblank and the
// receptors' donor cells and weights, per grid point) on the flow solver's nodes: what each node
// is, and each receptor's donors as (node, weight) pairs. The flow solver uses it for every
// variable (seed paper, "Dynamic overset approach"): field nodes carry the equations, a receptor
// takes its value from its donors (v_r = sum_d w_d v_d, and p_r - sum_d w_d p_d = 0 as a row of
// the pressure matrix), a hole is in no equation and keeps the value it has.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "shared/domain_connectivity.hpp"
#include "solver/mesh/dual_mesh.hpp"

namespace towtank {

enum class NodeRole : std::uint8_t { Field = 0, Receptor, Hole };

struct OversetNodes {
  std::vector<NodeRole> role;  // per node of the mesh
  // Receptor nodes, ascending, and their donors: those of receptors[r] are
  // donors[donor_start[r] .. donor_start[r+1]), weights summing to 1.
  std::vector<std::size_t> receptors;
  std::vector<std::size_t> donor_start{0};
  std::vector<std::pair<std::size_t, double>> donors;
  std::size_t orphans = 0;  // accepted orphans (kept as holes)

  std::size_t count(NodeRole r) const;
  // Every node a field node, no receptors (a mesh without overset).
  static OversetNodes all_field(std::size_t nodes);
};

// How a receptor takes its donors' values: Linear, the DCI's trilinear weights of the donor cell's
// corners (exact for linear fields on any grid); Quadratic, Lagrange weights over three points per
// direction around the donor cell (exact for quadratics in the donor grid's parameters, O(h^3)
// for smooth fields), falling back to Linear where that stencil would reach a hole or leave the
// grid. Linear interpolation of a curved profile leaves an O(h^2) error at the receptors, an O(1)
// viscous force on the fringe's field nodes: an extra pressure drop across an overlap, 6-12 times
// the quadratic donors' (known defect 6, docs/flow-solver.md).
enum class DonorOrder { Linear, Quadratic };

// Maps the DCI onto the mesh: its grids are the mesh's blocks of the same names, with the same
// dimensions. A mesh node shared by several block points (an O-grid seam) is a receptor if one
// of them is, else a field node if one is. Orphans (receptors without a donor) are refused,
// naming the grid, the point and its position, unless `accept_orphans`: then they keep their
// values like holes. `source` names the DCI in messages (an InputError).
template <int D>
OversetNodes overset_nodes(const DualMesh<D>& mesh, const connectivity::DomainConnectivity& dci, const std::string& source, bool accept_orphans = false,
                           DonorOrder order = DonorOrder::Quadratic);

}  // namespace towtank
