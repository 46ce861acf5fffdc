#include "solver/mesh/dual_mesh.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "shared/error.hpp"

namespace towtank {
namespace {

// The area vector of a path a -> b: its right-hand normal (dy, -dx), length |b - a|.
Eigen::Vector2d right_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return {b.y() - a.y(), -(b.x() - a.x())}; }

double triangle_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
}

// The vector area of the closed loop a -> b -> c -> d (planar or not): half the cross product
// of its diagonals, equal to sum_k x_k x x_(k+1) / 2 over the loop.
Eigen::Vector3d loop_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return 0.5 * (c - a).cross(d - b);
}

// The first moment about a of the loop a -> b -> c -> d, as the triangles (a, b, c) and
// (a, c, d): sum of (centroid - a) area^T.
Eigen::Matrix3d loop_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d s1 = 0.5 * (b - a).cross(c - a), s2 = 0.5 * (c - a).cross(d - a);
  return ((b + c - 2 * a) / 3) * s1.transpose() + ((c + d - 2 * a) / 3) * s2.transpose();
}

// The second moment about a of the loop a -> b -> c -> d, integral of (x - a)(x - a)^T |dS|, as
// the triangles (a, b, c) and (a, c, d): a triangle's is its area / 12 times
// (sum_k p_k p_k^T + s s^T), s = sum_k p_k, with its corners p_k taken from a.
Eigen::Matrix3d loop_second_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  auto triangle = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {  // the third corner at the origin
    Eigen::Matrix3d sum = p * p.transpose() + q * q.transpose();
    sum += (p + q) * (p + q).transpose();
    return Eigen::Matrix3d(p.cross(q).norm() / 24 * sum);
  };
  return triangle(b - a, c - a) + triangle(c - a, d - a);
}

std::uint64_t edge_key(std::size_t a, std::size_t b) {
  const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
  return (hi << 32) | lo;
}

// Union-find over the block points of all blocks.
struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t root(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = root(a), b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// "(x, y)" or "(x, y, z)", printf's %g.
template <int N>
std::string format_point(const Eigen::Matrix<double, N, 1>& x) {
  std::string s = N > 1 ? "(" : "";
  for (int d = 0; d < N; ++d) {
    char c[32];
    std::snprintf(c, sizeof c, "%g", x[d]);
    s += (d ? ", " : "") + std::string(c);
  }
  return N > 1 ? s + ")" : s;
}

template <int D>
Eigen::Matrix<double, D, 1> reduce(const Eigen::Vector3d& x) {
  return x.head<D>();
}

}  // namespace

const char* side_name(Side s) {
  static const char* names[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  return names[static_cast<int>(s)];
}

template <int D>
DualMesh<D>::DualMesh(const StructuredBlock& block, const std::vector<PeriodicPair>& periodic)
    : DualMesh(std::vector<StructuredBlock>{block}, periodic) {}

template <int D>
DualMesh<D>::DualMesh(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic, const std::vector<int>& groups) {
  if (blocks.empty()) throw InputError("the flow solver needs at least one block");
  if (!groups.empty() && groups.size() != blocks.size())
    throw std::invalid_argument("DualMesh: " + std::to_string(groups.size()) + " groups for " + std::to_string(blocks.size()) + " blocks");
  for (const StructuredBlock& b : blocks) {
    if (D == 2 && !b.is_planar()) throw InputError("block '" + b.name() + "': the 2D solver needs a planar block (nk = 1)");
    if (D == 3 && b.is_planar()) throw InputError("block '" + b.name() + "': the 3D solver needs a block with nk >= 2 (this one is planar)");
    if (b.ni() < 2 || b.nj() < 2) throw InputError("block '" + b.name() + "': needs at least 2 points in each direction");
  }
  merge_points(blocks, periodic, groups);
  build_duals();
  build_gradients();
}

template <int D>
bool DualMesh<D>::inside(int b, const Index& p) const {
  const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
  for (int d = 0; d < 3; ++d)
    if (p[d] < 0 || p[d] >= bn.n[d]) return false;
  return true;
}

template <int D>
std::size_t DualMesh<D>::node(int b, int i, int j, int k) const {
  return node(b, Index{i, j, k});
}

template <int D>
std::string DualMesh<D>::point_name(int, const Index& p) const {
  if (D == 2) return "(i, j) = (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ")";
  return "(i, j, k) = (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

template <int D>
std::string DualMesh<D>::describe(std::size_t n) const {
  return "block '" + block_name(owner_block_[n]) + "' grid point " + point_name(owner_block_[n], owner_point_[n]);
}

template <int D>
std::string DualMesh<D>::patch_name(int patch) const {
  return block_name(patch / sides) + "." + side_name(static_cast<Side>(patch % sides));
}

template <int D>
std::pair<typename DualMesh<D>::Vector, typename DualMesh<D>::Vector> DualMesh<D>::patch_ends(int patch) const {
  const int b = patch / sides, side = patch % sides, d = side / 2;
  const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
  Index first{0, 0, 0}, last{bn.n[0] - 1, bn.n[1] - 1, bn.n[2] - 1};
  first[d] = last[d] = side % 2 == 0 ? 0 : bn.n[d] - 1;
  return {local(b, first), local(b, last)};
}

template <int D>
typename DualMesh<D>::Vector DualMesh<D>::boundary_area(int patch, std::size_t n) const {
  for (std::size_t e = boundary_start_[n]; e < boundary_start_[n + 1]; ++e)
    if (boundary_[e].patch == patch) return boundary_[e].area;
  return Vector::Zero();
}

namespace {

// The points of one block side, in order, as indices into the flattened points of all blocks.
std::vector<std::size_t> side_points(const StructuredBlock& b, std::size_t offset, int side) {
  std::vector<std::size_t> p;
  const int d = side / 2, fixed = side % 2 == 0 ? 0 : b.dims()[static_cast<std::size_t>(d)] - 1;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        const int at[3] = {i, j, k};
        if (at[d] == fixed) p.push_back(offset + b.index(i, j, k));
      }
  return p;
}

}  // namespace

// Points of block boundaries closer than 1e-6 of the shortest grid edge at either become one node;
// so do the points of periodic sides, after the translation between the sides' centroids.
template <int D>
void DualMesh<D>::merge_points(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic, const std::vector<int>& groups) {
  std::vector<std::size_t> offset(blocks.size() + 1, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b) offset[b + 1] = offset[b] + blocks[b].point_count();
  std::vector<Vector> xb(offset.back());
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t n = 0; n < blocks[b].point_count(); ++n) xb[offset[b] + n] = reduce<D>(blocks[b].point(n));
  struct Candidate {
    std::size_t point;
    double tolerance;
    int group;
  };
  std::vector<Candidate> candidates;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::array<int, 3> n = blocks[b].dims();
    for (std::size_t q = 0; q < blocks[b].point_count(); ++q) {
      const IJK ijk = blocks[b].ijk(q);
      const Index p{ijk.i, ijk.j, ijk.k};
      bool on_side = false;
      for (int d = 0; d < D; ++d) on_side = on_side || p[d] == 0 || p[d] == n[d] - 1;
      if (!on_side) continue;
      double shortest = std::numeric_limits<double>::infinity();
      for (int d = 0; d < D; ++d)
        for (int step : {-1, 1}) {
          Index r = p;
          r[d] += step;
          if (r[d] < 0 || r[d] >= n[d]) continue;
          const double len = (xb[offset[b] + blocks[b].index(r[0], r[1], r[2])] - xb[offset[b] + q]).norm();
          if (len > 0) shortest = std::min(shortest, len);
        }
      if (std::isfinite(shortest)) candidates.push_back({offset[b] + q, 1e-6 * shortest, groups.empty() ? 0 : groups[b]});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& c) { return xb[a.point].x() < xb[c.point].x(); });
  DisjointSets sets(xb.size());
  for (std::size_t a = 0; a < candidates.size(); ++a)
    for (std::size_t c = a + 1; c < candidates.size() && xb[candidates[c].point].x() - xb[candidates[a].point].x() <= candidates[a].tolerance; ++c)
      if (candidates[c].group == candidates[a].group &&
          (xb[candidates[c].point] - xb[candidates[a].point]).norm() <= std::min(candidates[a].tolerance, candidates[c].tolerance))
        sets.join(candidates[a].point, candidates[c].point);
  for (const PeriodicPair& pair : periodic) {
    auto name = [&](int patch) { return blocks[static_cast<std::size_t>(patch / sides)].name() + "." + side_name(static_cast<Side>(patch % sides)); };
    auto points = [&](int patch) {
      return side_points(blocks[static_cast<std::size_t>(patch / sides)], offset[static_cast<std::size_t>(patch / sides)], patch % sides);
    };
    const std::vector<std::size_t> a = points(pair.patch_a), b = points(pair.patch_b);
    if (pair.patch_a == pair.patch_b || a.size() != b.size())
      throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + ": " +
                       (pair.patch_a == pair.patch_b ? std::string("a side cannot be its own partner")
                                                     : "they have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                                           " points; periodic sides need matching points"));
    Vector ca = Vector::Zero(), cb = Vector::Zero();
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < a.size(); ++k) {
      ca += xb[a[k]] / double(a.size()), cb += xb[b[k]] / double(b.size());
      if (k > 0) shortest = std::min({shortest, (xb[a[k]] - xb[a[k - 1]]).norm(), (xb[b[k]] - xb[b[k - 1]]).norm()});
    }
    const Vector t = cb - ca;
    const double tolerance = 1e-6 * shortest;
    if (t.norm() <= tolerance) throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + " coincide: join them as an interface instead");
    for (std::size_t k = 0; k < a.size(); ++k) {
      std::size_t best = b[0];
      for (std::size_t q : b)
        if ((xb[a[k]] + t - xb[q]).norm() < (xb[a[k]] + t - xb[best]).norm()) best = q;
      if (!((xb[a[k]] + t - xb[best]).norm() <= tolerance)) {
        const std::string text = "point " + std::to_string(k) + " of " + name(pair.patch_a) + " at " + format_point(xb[a[k]]) + ", moved by the period " +
                                 format_point(t) + ", meets no point of " + name(pair.patch_b) + " (the nearest is " +
                                 format_point(Eigen::Matrix<double, 1, 1>((xb[a[k]] + t - xb[best]).norm())) + " away)";
        throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + " do not match: " + text);
      }
      sets.join(a[k], best);
    }
    periods_.push_back(t);
  }
  std::vector<std::size_t> id(xb.size(), std::numeric_limits<std::size_t>::max());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    BlockNodes bn{blocks[b].name(), blocks[b].dims(), {}, {}};
    bn.x.assign(xb.begin() + static_cast<long>(offset[b]), xb.begin() + static_cast<long>(offset[b + 1]));
    bn.node.resize(blocks[b].point_count());
    for (std::size_t n = 0; n < blocks[b].point_count(); ++n) {
      const std::size_t r = sets.root(offset[b] + n);
      if (id[r] == std::numeric_limits<std::size_t>::max()) {
        id[r] = x_.size();
        x_.push_back(xb[r]);
        owner_block_.push_back(static_cast<int>(b));
        const IJK p = blocks[b].ijk(n);
        owner_point_.push_back({p.i, p.j, p.k});
        multiplicity_.push_back(0);
      }
      bn.node[n] = id[r];
      ++multiplicity_[id[r]];
    }
    blocks_.push_back(std::move(bn));
  }
  shared_nodes_ = static_cast<std::size_t>(std::count_if(multiplicity_.begin(), multiplicity_.end(), [](int m) { return m > 1; }));
}

// The edges of every block, i-edges, then j-edges (then k-edges), block after block: each is an
// interior face (its area summed over the cells around it).
template <int D>
void DualMesh<D>::build_faces(std::unordered_map<std::uint64_t, std::size_t>& face_of) {
  for (int b = 0; b < block_count(); ++b) {
    const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
    for (int d = 0; d < D; ++d)
      for (int k = 0; k < bn.n[2]; ++k)
        for (int j = 0; j < bn.n[1]; ++j)
          for (int i = 0; i < bn.n[0]; ++i) {
            Index p{i, j, k}, q = p;
            ++q[d];
            if (q[d] >= bn.n[d]) continue;
            const std::size_t a = node(b, p), c = node(b, q);
            if (a == c)
              throw InputError(describe(a) + ": two neighbouring grid points coincide (a collapsed edge); the solver needs cells of positive " +
                               (D == 2 ? "area" : "volume"));
            const Vector &xa = local(b, p), &xc = local(b, q);
            if (face_of.emplace(edge_key(a, c), faces_.size()).second) faces_.push_back({a, c, Vector::Zero(), 0.5 * (xa + xc), xc - xa, Matrix::Zero(), Matrix::Zero()});
          }
  }
}

// Boundary pieces with the same node and patch summed (areas, first and second moments about the
// node), sorted by node and patch.
template <int D>
void DualMesh<D>::add_boundary(std::vector<BoundaryFace>& pieces) {
  struct Sum {
    Vector area = Vector::Zero();
    Matrix moment = Matrix::Zero(), second_moment = Matrix::Zero();
  };
  std::map<std::pair<std::size_t, int>, Sum> sum;
  for (const BoundaryFace& e : pieces) {
    Sum& s = sum[std::pair{e.node, e.patch}];
    s.area += e.area;
    s.moment += e.moment;
    s.second_moment += e.second_moment;
  }
  boundary_start_.assign(nodes() + 1, 0);
  for (const auto& [key, s] : sum) {
    boundary_.push_back({key.first, key.second, s.area, s.moment, s.second_moment});
    ++boundary_start_[key.first + 1];
  }
  std::partial_sum(boundary_start_.begin(), boundary_start_.end(), boundary_start_.begin());
}

// 2D: faces, volumes and boundary half edges, quadrilateral by quadrilateral. For the
// counter-clockwise edge c_k -> c_k+1 of a quadrilateral with centroid C and edge midpoint M, the
// dual face segment M -> C separates c_k from c_k+1 with area right_normal(M, C), oriented from c_k
// to c_k+1; on a boundary edge, c_k gets the outward half edge right_normal(x_k, M) and c_k+1
// right_normal(M, x_k+1).
template <>
void DualMesh<2>::build_duals() {
  std::unordered_map<std::uint64_t, std::size_t> face_of;
  build_faces(face_of);
  volume_.assign(nodes(), 0.0);
  std::vector<int> quads_at_face(faces_.size(), 0), turning(faces_.size(), 0);  // turning: +1 per cell passing a -> b, -1 for b -> a
  struct HalfEdges {
    std::size_t face;
    BoundaryFace first, second;
  };
  std::vector<HalfEdges> half_edges;
  for (int b = 0; b < block_count(); ++b)
    for (int j = 0; j + 1 < nj(b); ++j)
      for (int i = 0; i + 1 < ni(b); ++i) {
        const Index at[4] = {{i, j, 0}, {i + 1, j, 0}, {i + 1, j + 1, 0}, {i, j + 1, 0}};  // counter-clockwise
        const std::size_t corner[4] = {node(b, at[0]), node(b, at[1]), node(b, at[2]), node(b, at[3])};
        const Eigen::Vector2d x[4] = {local(b, at[0]), local(b, at[1]), local(b, at[2]), local(b, at[3])};  // in the block's frame
        // The block side each edge lies on, or -1: edge k joins corner k and k+1.
        const int edge_side[4] = {j == 0 ? 2 : -1, i + 2 == ni(b) ? 1 : -1, j + 2 == nj(b) ? 3 : -1, i == 0 ? 0 : -1};
        const Eigen::Vector2d c = 0.25 * (x[0] + x[1] + x[2] + x[3]);
        for (int k = 0; k < 4; ++k) {
          const std::size_t p = corner[k], next = corner[(k + 1) % 4];
          const Eigen::Vector2d &xp = x[k], &xnext = x[(k + 1) % 4], &xprev = x[(k + 3) % 4];
          const Eigen::Vector2d m = 0.5 * (xp + xnext);
          const double area = triangle_area(xp, m, c) + triangle_area(xp, c, 0.5 * (xp + xprev));
          if (!(area > 0))
            throw InputError("block '" + block_name(b) + "': quadrilateral (" + std::to_string(i) + ", " + std::to_string(j) +
                             ") is folded, degenerate or left-handed; check the grid with towtank grid info");
          volume_[p] += area;
          const std::size_t f = face_of.at(edge_key(p, next));
          const Eigen::Vector2d piece = (faces_[f].a == p ? 1.0 : -1.0) * right_normal(m, c);
          faces_[f].area += piece;
          faces_[f].moment += 0.5 * (c - m) * piece.transpose();  // the segment's centroid, from the edge midpoint m
          faces_[f].second_moment += piece.norm() / 3 * (c - m) * (c - m).transpose();  // the segment m -> c
          ++quads_at_face[f];
          turning[f] += faces_[f].a == p ? 1 : -1;
          if (edge_side[k] >= 0) {
            const int patch = sides * b + edge_side[k];
            // each half edge is straight: its moment about its node is (centroid - node) area^T,
            // its second moment |area| e e^T / 3 with e from the node to the edge midpoint
            const Eigen::Vector2d out_p = right_normal(xp, m), out_next = right_normal(m, xnext);
            half_edges.push_back({f,
                                  {p, patch, out_p, 0.5 * (m - xp) * out_p.transpose(), out_p.norm() / 3 * (m - xp) * (m - xp).transpose()},
                                  {next, patch, out_next, 0.5 * (m - xnext) * out_next.transpose(),
                                   out_next.norm() / 3 * (m - xnext) * (m - xnext).transpose()}});
          }
        }
      }
  for (std::size_t f = 0; f < faces_.size(); ++f)
    if (quads_at_face[f] > 2 || std::abs(turning[f]) > 1) {  // two cells on the same side of an edge overlap
      char xy[80];
      std::snprintf(xy, sizeof xy, "(%g, %g)", faces_[f].midpoint.x(), faces_[f].midpoint.y());
      throw InputError("blocks overlap: the grid edge at " + std::string(xy) + " (" + describe(faces_[f].a) + ") belongs to " +
                       std::to_string(quads_at_face[f]) + " cells; point-matched blocks may share edges only on their sides (overlapping grids are overset)");
    }
  // Edges with one cell are the domain's boundary; those with two (an interface, a seam) are interior.
  std::vector<BoundaryFace> pieces;
  for (const HalfEdges& h : half_edges)
    if (quads_at_face[h.face] == 1) pieces.insert(pieces.end(), {h.first, h.second});
  add_boundary(pieces);
}

namespace {

// The trilinear map of a hexahedron (corners x[a0 + 2 a1 + 4 a2]) at parameters s (each 0, 1/2
// or 1): corners, edge midpoints, face centroids and the centroid. A point shared by two cells is
// computed from the same corners in the same order by both, so it is the same to the last bit.
Eigen::Vector3d trilinear(const Eigen::Vector3d (&x)[8], const std::array<double, 3>& s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int c = 0; c < 8; ++c) {
    double w = 1;
    for (int d = 0; d < 3; ++d) w *= (c >> d & 1) ? s[static_cast<std::size_t>(d)] : 1 - s[static_cast<std::size_t>(d)];
    if (w != 0) sum += w * x[c];
  }
  return sum;
}

// The volume of a hexahedron (corners v[a0 + 2 a1 + 4 a2], right-handed) by the divergence
// theorem, V = (1/3) sum_faces x_f . S_f, each face's vector area from its diagonals.
double hexahedron_volume(const Eigen::Vector3d (&v)[8]) {
  double volume = 0;
  for (int d = 0; d < 3; ++d) {
    const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    for (int s = 0; s < 2; ++s) {
      auto at = [&](int t1, int t2) { return v[(s << d) | (t1 << d1) | (t2 << d2)]; };
      const Eigen::Vector3d area = (s ? 0.5 : -0.5) * (at(1, 1) - at(0, 0)).cross(at(0, 1) - at(1, 0));
      volume += 0.25 * (at(0, 0) + at(1, 0) + at(1, 1) + at(0, 1)).dot(area) / 3;
    }
  }
  return volume;
}

}  // namespace

// 3D: hexahedron by hexahedron. The dual cell's part in a hexahedron is the corner's
// sub-hexahedron (the trilinear map at parameters 0 or 1/2 towards the corner); the dual face of
// an edge d (other directions d1, d2 = d+1, d+2 cyclic) at the sides e1, e2 of the hexahedron is
// the loop (edge midpoint M, centroid F2 of the face across d2, centroid C, centroid F1 of the
// face across d1), oriented along the edge. A hexahedron face on a block side gives each of its
// corners its quarter, outward; hexahedron faces shared by two blocks are interior.
template <>
void DualMesh<3>::build_duals() {
  std::unordered_map<std::uint64_t, std::size_t> face_of;
  build_faces(face_of);
  volume_.assign(nodes(), 0.0);
  std::vector<int> cells_at_face(faces_.size(), 0);
  struct SideFace {
    std::array<std::size_t, 4> key;  // its nodes, sorted
    std::array<BoundaryFace, 4> quarters;
  };
  std::vector<SideFace> side_faces;
  std::map<std::array<std::size_t, 4>, int> side_count;
  for (int b = 0; b < block_count(); ++b) {
    const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
    for (int k = 0; k + 1 < bn.n[2]; ++k)
      for (int j = 0; j + 1 < bn.n[1]; ++j)
        for (int i = 0; i + 1 < bn.n[0]; ++i) {
          const Index origin{i, j, k};
          Eigen::Vector3d x[8];
          std::size_t corner[8];
          for (int c = 0; c < 8; ++c) {
            const Index p{i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)};
            x[c] = local(b, p);
            corner[c] = node(b, p);
          }
          const Eigen::Vector3d centre = trilinear(x, {0.5, 0.5, 0.5});
          for (int c = 0; c < 8; ++c) {
            Eigen::Vector3d sub[8];
            int flips = 0;
            for (int m = 0; m < 8; ++m) {
              std::array<double, 3> s;
              for (int d = 0; d < 3; ++d) s[static_cast<std::size_t>(d)] = (m >> d & 1) ? 0.5 : (c >> d & 1);
              sub[m] = trilinear(x, s);
            }
            for (int d = 0; d < 3; ++d) flips += c >> d & 1;
            const double v = (flips % 2 ? -1.0 : 1.0) * hexahedron_volume(sub);
            if (!(v > 0))
              throw InputError("block '" + block_name(b) + "': hexahedron " + point_name(b, origin) +
                               " is folded, degenerate or left-handed; check the grid with towtank grid info");
            volume_[corner[c]] += v;
          }
          for (int d = 0; d < 3; ++d) {
            const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
            for (int e1 = 0; e1 < 2; ++e1)
              for (int e2 = 0; e2 < 2; ++e2) {
                std::array<double, 3> s;
                auto point = [&](double sd, double s1, double s2) {
                  s[static_cast<std::size_t>(d)] = sd, s[static_cast<std::size_t>(d1)] = s1, s[static_cast<std::size_t>(d2)] = s2;
                  return trilinear(x, s);
                };
                const Eigen::Vector3d m = point(0.5, e1, e2), f1 = point(0.5, e1, 0.5), f2 = point(0.5, 0.5, e2);
                const double sign = (e1 ? -1.0 : 1.0) * (e2 ? -1.0 : 1.0);
                const Eigen::Vector3d area = sign * loop_area(m, f2, centre, f1);
                const std::size_t p = corner[(e1 << d1) | (e2 << d2)], q = corner[(1 << d) | (e1 << d1) | (e2 << d2)];
                const std::size_t f = face_of.at(edge_key(p, q));
                const double orientation = faces_[f].a == p ? sign : -sign;
                faces_[f].area += (faces_[f].a == p ? 1.0 : -1.0) * area;
                faces_[f].moment += orientation * loop_moment(m, f2, centre, f1);
                faces_[f].second_moment += loop_second_moment(m, f2, centre, f1);
                ++cells_at_face[f];
              }
            // This hexahedron's faces across d on the block's sides.
            for (int s = 0; s < 2; ++s) {
              if (origin[d] + s != (s ? bn.n[d] - 1 : 0)) continue;
              SideFace side;
              std::array<double, 3> t;
              auto point = [&](double t1, double t2) {
                t[static_cast<std::size_t>(d)] = s, t[static_cast<std::size_t>(d1)] = t1, t[static_cast<std::size_t>(d2)] = t2;
                return trilinear(x, t);
              };
              const Eigen::Vector3d centroid = point(0.5, 0.5);
              const int patch = sides * b + 2 * d + s;
              for (int t1 = 0; t1 < 2; ++t1)
                for (int t2 = 0; t2 < 2; ++t2) {
                  const double sign = (t1 ? -1.0 : 1.0) * (t2 ? -1.0 : 1.0) * (s ? 1.0 : -1.0);
                  const Eigen::Vector3d x0 = point(t1, t2), x1 = point(0.5, t2), x3 = point(t1, 0.5);
                  const Eigen::Vector3d area = sign * loop_area(x0, x1, centroid, x3);
                  const std::size_t n = corner[(s << d) | (t1 << d1) | (t2 << d2)];
                  side.key[static_cast<std::size_t>(2 * t1 + t2)] = n;
                  side.quarters[static_cast<std::size_t>(2 * t1 + t2)] = {n, patch, area, sign * loop_moment(x0, x1, centroid, x3),
                                                                          loop_second_moment(x0, x1, centroid, x3)};
                }
              std::sort(side.key.begin(), side.key.end());
              ++side_count[side.key];
              side_faces.push_back(side);
            }
          }
        }
  }
  for (std::size_t f = 0; f < faces_.size(); ++f)
    if (cells_at_face[f] > 4) {
      char xyz[120];
      std::snprintf(xyz, sizeof xyz, "(%g, %g, %g)", faces_[f].midpoint.x(), faces_[f].midpoint.y(), faces_[f].midpoint.z());
      throw InputError("blocks overlap: the grid edge at " + std::string(xyz) + " (" + describe(faces_[f].a) + ") belongs to " +
                       std::to_string(cells_at_face[f]) + " cells; point-matched blocks may share grid points only on their sides (overlapping grids are overset)");
    }
  // Block-side faces of one hexahedron are the domain's boundary; of two (an interface, a seam), interior.
  std::vector<BoundaryFace> pieces;
  for (const SideFace& side : side_faces) {
    const int count = side_count.at(side.key);
    if (count > 2)
      throw InputError("blocks overlap: the grid face with " + describe(side.key[0]) + " belongs to " + std::to_string(count) +
                       " block sides; point-matched blocks may share a face only pairwise (overlapping grids are overset)");
    if (count == 1) pieces.insert(pieces.end(), side.quarters.begin(), side.quarters.end());
  }
  add_boundary(pieces);
}

template class DualMesh<2>;
template class DualMesh<3>;

}  // namespace towtank
