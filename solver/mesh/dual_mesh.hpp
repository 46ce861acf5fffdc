#pragma once
// The median-dual control volumes of one or several structured blocks (node-centred, vertex-based
// finite volumes), planar (D = 2, blocks with nk = 1) or in space (D = 3):
//   2D: the dual cell of a node is bounded by the segments joining the centroids of the
//       quadrilaterals around it to the midpoints of its edges;
//   3D: in each hexahedron around it, by the quadrilaterals (edge midpoint, face centroid, cell
//       centroid, face centroid) of the hexahedron's edges at the node (the node's sub-hexahedron
//       whose corners are the trilinear map at parameters 0 or 1/2);
// and, on the domain's boundary, by the boundary's pieces around the node (half edges in 2D,
// quarter faces in 3D).
//
// Blocks are joined where their points coincide: points of different blocks (or of one block, an
// O-grid seam j = 0 == j = nj-1) closer than 1e-6 of their shortest grid edge are one node. A
// boundary edge (2D) or face (3D) of two blocks is then interior: its dual face gets pieces from
// both blocks' cells, so a point-matched interface in any face orientation, and an O-grid seam,
// are interior to the mesh. Boundary pieces of one block only are the domain's boundary and belong
// to a patch: (block, side), sides IMin, IMax, JMin, JMax (and KMin, KMax in 3D) of that block.
// Periodic sides are joined the same way, after a translation (the period): a node on the seam
// has one representative position (point()), so geometry is taken in each cell's own frame (its
// block's points) and relations between nodes are edge vectors (Face::edge), never the
// difference of two nodes' positions.
//
//   - face between nodes a and b: area vector S, oriented from a to b
//   - boundary faces of a node, per patch, outward
//   - volume of the dual cell (its area and unit depth in 2D)
// Every dual cell closes exactly (its area vectors sum to zero: each piece is the vector area of
// a closed loop, and the pieces of a sub-cell form a closed surface), which is the discrete
// geometric conservation law: a uniform flow has zero flux balance on any grid.
// Node gradients: the grid metrics, grad(phi) = M^-T (phi_xi, phi_eta, phi_zeta), M = dx/dxi
// (in 2D written with the cofactors, (1/J) (S^xi phi_xi + S^eta phi_eta)), central differences
// inside a block and across an interface or seam (the grid line continues into the joined
// block), one-sided on the domain's boundary; at nodes shared by three block points or more
// (where blocks meet at a corner or an edge) a least-squares fit over the edge neighbours. Both
// are exact for linear phi.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "shared/rigid_transform.hpp"
#include "shared/structured_block.hpp"

namespace towtank {

enum class Side { IMin = 0, IMax, JMin, JMax, KMin, KMax };
const char* side_name(Side s);  // "imin", "imax", "jmin", "jmax", "kmin", "kmax"

// Two block sides joined periodically: each point of side a, moved by the translation between the
// sides, is a point of side b (patches as DualMesh::patch).
struct PeriodicPair {
  int patch_a, patch_b;
};

template <int D>
class DualMesh {
 public:
  static_assert(D == 2 || D == 3, "planar or spatial meshes");
  static constexpr int dimension = D;
  using Vector = Eigen::Matrix<double, D, 1>;
  using Matrix = Eigen::Matrix<double, D, D>;
  // An interior dual face between nodes a and b: area vector oriented from a to b, the midpoint
  // of the edge a-b and the edge vector from a to b (in a cell's frame: across a periodic seam it
  // is not point(b) - point(a)), and the face's first moment about the edge midpoint,
  // moment = integral over the face of (x - midpoint) dS^T, so that the flux of a linear field
  // is v(midpoint) . area + sum_i grad(v_i) . moment.col(i). It vanishes where the face is
  // symmetric about the edge (a uniform grid's interior); a face cut by the domain's boundary
  // lies on one side of its edge, and there it is O(h) times the area. The second moment about
  // the midpoint, integral over the face of (x - midpoint)(x - midpoint)^T |dS|, gives a
  // quadratic field's flux, v(midpoint) . area + sum_i grad(v_i) . moment.col(i)
  // + tr(H Q) / 2 with H = sum_i n_i hess(v_i), n = area / |area| (exact for a planar face;
  // FlowOptions::quadratic_face_fluxes).
  struct Face {
    std::size_t a, b;
    Vector area;
    Vector midpoint;
    Vector edge;
    Matrix moment;
    Matrix second_moment;
  };
  // The outward boundary area of `node` on `patch` and its first moment about the node,
  // moment = integral over the area of (x - point(node)) dS^T, so that the flux of a linear field
  // is v(node) . area + sum_i grad(v_i) . moment.col(i). It is O(h) times the area where the area
  // lies on one side of the node (a box's edges and corners, stretched sides); on a curved side
  // the pieces' normals differ, and it is not (centroid - node) area^T: that misses O(h^2 kappa)
  // of the area (known defect 4, docs/flow-solver.md). second_moment: the integral of
  // (x - point(node)) (x - point(node))^T |dS| (an outlet's quadratic face flux).
  struct BoundaryFace {
    std::size_t node;
    int patch;
    Vector area;
    Matrix moment;
    Matrix second_moment = Matrix::Zero();
  };
  // An edge neighbour of a node, with the edge vector to it.
  struct Neighbour {
    std::size_t node;
    Vector offset;  // from the node to this neighbour (an edge vector)
  };
  using Stencil = std::vector<std::pair<std::size_t, Vector>>;  // grad(phi)_n = sum_m w_m phi_m

  // 2D: planar blocks (nk = 1); 3D: nk >= 2. Right-handed blocks.
  // `groups` (one per block, or empty: all in one): blocks join only within their group. The
  // grids of an overset assembly overlap without sharing nodes, so each is a group of its own:
  // a point of one grid that happens to coincide with a point of another stays two nodes.
  explicit DualMesh(const StructuredBlock& block, const std::vector<PeriodicPair>& periodic = {});
  explicit DualMesh(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic = {},
                    const std::vector<int>& groups = {});

  std::size_t nodes() const { return x_.size(); }
  const Vector& point(std::size_t n) const { return x_[n]; }
  double volume(std::size_t n) const { return volume_[n]; }
  // All interior faces; of one block, its i-faces, then its j-faces (then k-faces), block after block.
  const std::vector<Face>& faces() const { return faces_; }

  // Blocks and their points.
  int block_count() const { return static_cast<int>(blocks_.size()); }
  const std::string& block_name(int b) const { return blocks_[static_cast<std::size_t>(b)].name; }
  int ni(int b = 0) const { return blocks_[static_cast<std::size_t>(b)].n[0]; }
  int nj(int b = 0) const { return blocks_[static_cast<std::size_t>(b)].n[1]; }
  int nk(int b = 0) const { return blocks_[static_cast<std::size_t>(b)].n[2]; }
  // The node of block b's point (i, j, k).
  std::size_t node(int i, int j) const { return node(0, i, j, 0); }
  std::size_t node(int b, int i, int j, int k = 0) const;
  // "block 'name' grid point (i, j) = (..)" (or (i, j, k)) of the node's first block point.
  std::string describe(std::size_t n) const;
  // Nodes shared by two block points or more (interfaces, seams).
  std::size_t shared_nodes() const { return shared_nodes_; }
  // The translation from side a to side b of each periodic pair.
  const std::vector<Vector>& periods() const { return periods_; }

  // Patches: 2D per block, patch = 2 D b + side. A patch of an interface or seam has no faces.
  static constexpr int sides = 2 * D;
  int patch_count() const { return sides * block_count(); }
  static int patch(int block, Side s) { return sides * block + static_cast<int>(s); }
  std::string patch_name(int patch) const;  // "block.imin"
  // The first and last points of the patch's block side (a parabolic inlet spans them in 2D).
  std::pair<Vector, Vector> patch_ends(int patch) const;
  // Boundary faces, sorted by node and then patch; those of node n are
  // boundary_faces()[boundary_start(n) .. boundary_start(n+1)).
  const std::vector<BoundaryFace>& boundary_faces() const { return boundary_; }
  std::size_t boundary_start(std::size_t n) const { return boundary_start_[n]; }
  bool on_boundary(std::size_t n) const { return boundary_start_[n] < boundary_start_[n + 1]; }
  // Outward boundary area of node n on `patch` (zero unless the node lies on it).
  Vector boundary_area(int patch, std::size_t n) const;
  Vector boundary_area(Side side, std::size_t n) const { return boundary_area(static_cast<int>(side), n); }

  const std::vector<Neighbour>& neighbours(std::size_t n) const { return neighbours_[n]; }

  // Moving grids (dual_mesh_motion.cpp): places each block rigidly, `placement[b]` taking block
  // b's points as built (its reference position) to where they are now. Every geometric quantity
  // follows exactly: points, midpoints x -> R x + t; areas, edges, offsets, gradient weights
  // v -> R v; first moments M -> R M R^T; volumes stay. Each call starts from the reference
  // position, so placements do not accumulate round-off. Blocks that share nodes must have the
  // same placement; periodic meshes and, in 2D, rotations out of the plane are refused
  // (std::invalid_argument).
  void place(const std::vector<RigidTransform>& placement);
  // The placement of block b now (identity until place()).
  const RigidTransform& placement(int b) const;
  // The block whose points a node's geometry follows (its first block point's).
  int owner_block(std::size_t n) const { return owner_block_[n]; }
  // The points of block b where it is now, in its point order (i fastest).
  const std::vector<Vector>& block_points(int b) const { return blocks_[static_cast<std::size_t>(b)].x; }

  // Gradient at every node of a nodal field (exact for linear fields).
  std::vector<Vector> gradient(const std::vector<double>& phi) const;
  // The same at the nodes `at` only (into a full-length `out`).
  void gradient(const std::vector<double>& phi, const std::vector<std::size_t>& at, std::vector<Vector>& out) const;
  // The same gradient at one node as weights.
  Stencil gradient_stencil(std::size_t n) const;
  // The gradient at a boundary node with three-point one-sided differences across the block's
  // boundary (exact for quadratics along the grid line): wall shear stress at second order. Nodes
  // shared by three block points or more take a quadratic least-squares fit over the nodes within
  // two edges (exact for quadratics).
  // Boundary nodes only (std::logic_error otherwise); made once with the mesh.
  const Stencil& wall_gradient_stencil(std::size_t n) const;

 private:
  struct BlockNodes {
    std::string name;
    std::array<int, 3> n;           // ni, nj, nk (nk = 1 in 2D)
    std::vector<std::size_t> node;  // of point (i, j, k): node[i + ni (j + nj k)]
    std::vector<Vector> x;          // the block's own points
    std::size_t at(const std::array<int, 3>& p) const {
      return static_cast<std::size_t>(p[0]) + static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(p[1]) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(p[2]));
    }
  };
  using Index = std::array<int, 3>;
  const Vector& local(int b, const Index& p) const { return blocks_[static_cast<std::size_t>(b)].x[blocks_[static_cast<std::size_t>(b)].at(p)]; }
  std::size_t node(int b, const Index& p) const { return blocks_[static_cast<std::size_t>(b)].node[blocks_[static_cast<std::size_t>(b)].at(p)]; }
  bool inside(int b, const Index& p) const;
  std::string point_name(int b, const Index& p) const;  // "(i, j) = (..)"
  Vector offset_to(std::size_t n, std::size_t m) const;  // edge vector n -> m of neighbours
  void merge_points(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic, const std::vector<int>& groups);
  void build_faces(std::unordered_map<std::uint64_t, std::size_t>& face_of);
  void build_duals();  // per dimension (dual_mesh.cpp)
  void add_boundary(std::vector<BoundaryFace>& pieces);
  void build_gradients();
  void add_metric_stencil(int b, const Index& p, bool second_order_boundary, Stencil& w) const;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // The continuation of the owner block's grid line from node n across a joined side, direction
  // 0 .. 2D-1 = -i, +i, -j, +j, -k, +k; kNone on the domain's boundary.
  std::size_t across(std::size_t n, int direction) const;
  void find_across();
  void add_least_squares_stencil(std::size_t n, Stencil& w) const;
  void add_quadratic_least_squares_stencil(std::size_t n, Stencil& w) const;

  std::vector<BlockNodes> blocks_;
  std::vector<Vector> x_;
  std::vector<double> volume_;
  std::vector<Face> faces_;
  std::vector<BoundaryFace> boundary_;
  std::vector<std::size_t> boundary_start_;
  std::vector<int> owner_block_;    // the first block point of each node
  std::vector<Index> owner_point_;
  std::vector<int> multiplicity_;   // how many block points share the node
  std::size_t shared_nodes_ = 0;
  std::unordered_map<std::uint64_t, std::size_t> across_;  // 2D n + direction -> node
  std::vector<std::vector<Neighbour>> neighbours_;        // edge neighbours of each node
  std::vector<Vector> periods_;
  // Gradient stencils of all nodes (CSR): grad_n = sum_e w_e phi[col_e].
  std::vector<std::size_t> grad_start_, grad_col_;
  std::vector<Vector> grad_weight_;
  std::unordered_map<std::size_t, Stencil> wall_stencils_;
  // The geometry as built, kept by the first place() (moving grids only).
  struct Reference;
  std::shared_ptr<const Reference> reference_;
  std::vector<RigidTransform> placement_;
};

using DualMesh2d = DualMesh<2>;
using DualMesh3d = DualMesh<3>;
using DualFace = DualMesh2d::Face;
using BoundaryFace = DualMesh2d::BoundaryFace;

}  // namespace towtank
