#pragma once
// The median-dual control volumes of one or several planar structured blocks (node-centred,
// vertex-based finite volumes): the dual cell of a node is bounded by the segments joining the
// centroids of the quadrilaterals around it to the midpoints of its edges, and, on the domain's
// boundary, by half edges of the boundary.
//
// Blocks are joined where their points coincide: points of different blocks (or of one block, an
// O-grid seam j = 0 == j = nj-1) closer than 1e-6 of their shortest grid edge are one node. An
// edge of two blocks' boundaries is then an interior edge: its dual face gets one half from each
// block's quadrilateral, so a point-matched interface in any face orientation, and an O-grid seam,
// are interior to the mesh. Edges on one block's boundary only are the domain's boundary and belong
// to a patch: (block, side), with sides IMin, IMax, JMin, JMax of that block.
// Periodic sides are joined the same way, after a translation (the period): a node on the seam
// has one representative position (point()), so geometry is taken in each cell's own frame (its
// block's points) and relations between nodes are edge vectors (DualFace::edge), never the
// difference of two nodes' positions.
//
//   - face between nodes a and b: area vector S, oriented from a to b
//   - boundary faces of a node, per patch, outward
//   - volume of the dual cell (its area; unit depth)
// Every dual cell closes exactly (its area vectors sum to zero), which is the discrete geometric
// conservation law: a uniform flow has zero flux balance on any grid.
// Node gradients: the grid metrics, grad(phi) = (1/J) (S^xi phi_xi + S^eta phi_eta), central
// differences inside a block and across an interface or seam (the grid line continues into the
// joined block), one-sided on the domain's boundary; at nodes shared by three block points or more
// (corners where blocks meet) a least-squares fit over the edge neighbours. Both are exact for
// linear phi.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <string>
#include <vector>

#include "shared/structured_block.hpp"

namespace towtank {

enum class Side { IMin = 0, IMax, JMin, JMax };
const char* side_name(Side s);  // "imin", "imax", "jmin", "jmax"

// An interior dual face between nodes a and b: area vector oriented from a to b, the midpoint of
// the edge a-b and the edge vector from a to b (in a cell's frame: across a periodic seam it is
// not point(b) - point(a)).
struct DualFace {
  std::size_t a, b;
  Eigen::Vector2d area;
  Eigen::Vector2d midpoint;
  Eigen::Vector2d edge;
};

// Two block sides joined periodically: each point of side a, moved by the translation between the
// sides, is a point of side b (patches as DualMesh2d::patch).
struct PeriodicPair {
  int patch_a, patch_b;
};

// The outward boundary area of `node` on `patch`.
struct BoundaryFace {
  std::size_t node;
  int patch;
  Eigen::Vector2d area;
};

class DualMesh2d {
 public:
  explicit DualMesh2d(const StructuredBlock& block, const std::vector<PeriodicPair>& periodic = {});  // planar block (nk = 1), right-handed
  explicit DualMesh2d(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic = {});

  std::size_t nodes() const { return x_.size(); }
  const Eigen::Vector2d& point(std::size_t n) const { return x_[n]; }
  double volume(std::size_t n) const { return volume_[n]; }
  // All interior faces; of one block, its i-faces then its j-faces, block after block.
  const std::vector<DualFace>& faces() const { return faces_; }

  // Blocks and their points.
  int block_count() const { return static_cast<int>(blocks_.size()); }
  const std::string& block_name(int b) const { return blocks_[static_cast<std::size_t>(b)].name; }
  int ni(int b = 0) const { return blocks_[static_cast<std::size_t>(b)].ni; }
  int nj(int b = 0) const { return blocks_[static_cast<std::size_t>(b)].nj; }
  // The node of block b's point (i, j).
  std::size_t node(int i, int j) const { return node(0, i, j); }
  std::size_t node(int b, int i, int j) const;
  // "block 'name' grid point (i, j)" of the node's first block point.
  std::string describe(std::size_t n) const;
  // Nodes shared by two block points or more (interfaces, seams).
  std::size_t shared_nodes() const { return shared_nodes_; }
  // The translation from side a to side b of each periodic pair.
  const std::vector<Eigen::Vector2d>& periods() const { return periods_; }

  // Patches: 4 per block, patch = 4 b + side. A patch of an interface or seam has no faces.
  int patch_count() const { return 4 * block_count(); }
  static int patch(int block, Side s) { return 4 * block + static_cast<int>(s); }
  std::string patch_name(int patch) const;  // "block.imin"
  // The first and last points of the patch's block side (a parabolic inlet spans them).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> patch_ends(int patch) const;
  // Boundary faces, sorted by node and then patch; those of node n are
  // boundary_faces()[boundary_start(n) .. boundary_start(n+1)).
  const std::vector<BoundaryFace>& boundary_faces() const { return boundary_; }
  std::size_t boundary_start(std::size_t n) const { return boundary_start_[n]; }
  // Outward boundary area of node n on `patch` (zero unless the node lies on it).
  Eigen::Vector2d boundary_area(int patch, std::size_t n) const;
  Eigen::Vector2d boundary_area(Side side, std::size_t n) const { return boundary_area(static_cast<int>(side), n); }

  // The edge neighbours of node n, each with the edge vector to it.
  struct Neighbour {
    std::size_t node;
    Eigen::Vector2d offset;  // from the node to this neighbour (an edge vector)
  };
  const std::vector<Neighbour>& neighbours(std::size_t n) const { return neighbours_[n]; }

  // Gradient at every node of a nodal field (exact for linear fields).
  std::vector<Eigen::Vector2d> gradient(const std::vector<double>& phi) const;
  // The same at the nodes `at` only (into a full-length `out`).
  void gradient(const std::vector<double>& phi, const std::vector<std::size_t>& at, std::vector<Eigen::Vector2d>& out) const;
  // The same gradient at one node as weights: grad(phi)_n = sum_m w_m phi_m.
  std::vector<std::pair<std::size_t, Eigen::Vector2d>> gradient_stencil(std::size_t n) const;
  // The gradient at a boundary node with three-point one-sided differences across the block's
  // boundary (exact for quadratics along the grid line): wall shear stress at second order. Nodes
  // shared by blocks take gradient_stencil.
  // Boundary nodes only (std::logic_error otherwise); made once with the mesh.
  const std::vector<std::pair<std::size_t, Eigen::Vector2d>>& wall_gradient_stencil(std::size_t n) const;

 private:
  struct BlockNodes {
    std::string name;
    int ni, nj;
    std::vector<std::size_t> node;  // of point (i, j): node[i + ni j]
    std::vector<Eigen::Vector2d> x;  // the block's own points
  };
  const Eigen::Vector2d& local(int b, int i, int j) const {
    const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
    return bn.x[static_cast<std::size_t>(i) + static_cast<std::size_t>(bn.ni) * static_cast<std::size_t>(j)];
  }
  Eigen::Vector2d offset_to(std::size_t n, std::size_t m) const;  // edge vector n -> m of neighbours
  void merge_points(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic);
  void build_duals();
  void build_gradients();
  void add_metric_stencil(int b, int i, int j, bool second_order_boundary, std::vector<std::pair<std::size_t, Eigen::Vector2d>>& w) const;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // The continuation of the owner block's grid line from node n across a joined side, direction
  // 0..3 = -i, +i, -j, +j; kNone on the domain's boundary.
  std::size_t across(std::size_t n, int direction) const;
  void find_across();
  void add_least_squares_stencil(std::size_t n, std::vector<std::pair<std::size_t, Eigen::Vector2d>>& w) const;

  std::vector<BlockNodes> blocks_;
  std::vector<Eigen::Vector2d> x_;
  std::vector<double> volume_;
  std::vector<DualFace> faces_;
  std::vector<BoundaryFace> boundary_;
  std::vector<std::size_t> boundary_start_;
  std::vector<int> owner_block_, owner_i_, owner_j_;  // the first block point of each node
  std::vector<int> multiplicity_;                     // how many block points share the node
  std::size_t shared_nodes_ = 0;
  std::unordered_map<std::uint64_t, std::size_t> across_;  // 4 n + direction -> node
  std::vector<std::vector<Neighbour>> neighbours_;        // edge neighbours of each node
  std::vector<Eigen::Vector2d> periods_;
  // Gradient stencils of all nodes (CSR): grad_n = sum_e w_e phi[col_e].
  std::vector<std::size_t> grad_start_, grad_col_;
  std::vector<Eigen::Vector2d> grad_weight_;
  std::unordered_map<std::size_t, std::vector<std::pair<std::size_t, Eigen::Vector2d>>> wall_stencils_;
};

}  // namespace towtank
