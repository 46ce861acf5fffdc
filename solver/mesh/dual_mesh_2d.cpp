#include "solver/mesh/dual_mesh_2d.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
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

}  // namespace

const char* side_name(Side s) {
  static const char* names[] = {"imin", "imax", "jmin", "jmax"};
  return names[static_cast<int>(s)];
}

DualMesh2d::DualMesh2d(const StructuredBlock& block, const std::vector<PeriodicPair>& periodic)
    : DualMesh2d(std::vector<StructuredBlock>{block}, periodic) {}

DualMesh2d::DualMesh2d(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic) {
  if (blocks.empty()) throw InputError("the 2D solver needs at least one block");
  for (const StructuredBlock& b : blocks) {
    if (!b.is_planar()) throw InputError("block '" + b.name() + "': the 2D solver needs a planar block (nk = 1)");
    if (b.ni() < 2 || b.nj() < 2) throw InputError("block '" + b.name() + "': needs at least 2 x 2 points");
  }
  merge_points(blocks, periodic);
  build_duals();
  build_gradients();
}

std::size_t DualMesh2d::node(int b, int i, int j) const {
  const BlockNodes& bn = blocks_[static_cast<std::size_t>(b)];
  return bn.node[static_cast<std::size_t>(i) + static_cast<std::size_t>(bn.ni) * static_cast<std::size_t>(j)];
}

std::string DualMesh2d::describe(std::size_t n) const {
  std::string s = "block '" + block_name(owner_block_[n]) + "' grid point (i, j) = (" + std::to_string(owner_i_[n]) + ", " + std::to_string(owner_j_[n]) + ")";
  return s;
}

std::string DualMesh2d::patch_name(int patch) const {
  return block_name(patch / 4) + "." + side_name(static_cast<Side>(patch % 4));
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> DualMesh2d::patch_ends(int patch) const {
  const int b = patch / 4, last_i = ni(b) - 1, last_j = nj(b) - 1;
  switch (static_cast<Side>(patch % 4)) {
    case Side::IMin: return {local(b, 0, 0), local(b, 0, last_j)};
    case Side::IMax: return {local(b, last_i, 0), local(b, last_i, last_j)};
    case Side::JMin: return {local(b, 0, 0), local(b, last_i, 0)};
    case Side::JMax: return {local(b, 0, last_j), local(b, last_i, last_j)};
  }
  return {};
}

Eigen::Vector2d DualMesh2d::boundary_area(int patch, std::size_t n) const {
  for (std::size_t e = boundary_start_[n]; e < boundary_start_[n + 1]; ++e)
    if (boundary_[e].patch == patch) return boundary_[e].area;
  return Eigen::Vector2d::Zero();
}

namespace {

// The points of one block side, in order, as indices into the flattened points of all blocks.
std::vector<std::size_t> side_points(const StructuredBlock& b, std::size_t offset, Side side) {
  std::vector<std::size_t> p;
  const int ni = b.ni(), nj = b.nj();
  const bool along_j = side == Side::IMin || side == Side::IMax;
  const int fixed = side == Side::IMin || side == Side::JMin ? 0 : along_j ? ni - 1 : nj - 1;
  for (int k = 0; k < (along_j ? nj : ni); ++k) {
    const int i = along_j ? fixed : k, j = along_j ? k : fixed;
    p.push_back(offset + static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * static_cast<std::size_t>(j));
  }
  return p;
}

}  // namespace

// Points of block boundaries closer than 1e-6 of the shortest grid edge at either become one node;
// so do the points of periodic sides, after the translation between the sides' centroids.
void DualMesh2d::merge_points(const std::vector<StructuredBlock>& blocks, const std::vector<PeriodicPair>& periodic) {
  std::vector<std::size_t> offset(blocks.size() + 1, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b) offset[b + 1] = offset[b] + blocks[b].point_count();
  std::vector<Eigen::Vector2d> xb(offset.back());
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t n = 0; n < blocks[b].point_count(); ++n) xb[offset[b] + n] = {blocks[b].x()[n], blocks[b].y()[n]};
  struct Candidate {
    std::size_t point;
    double tolerance;
  };
  std::vector<Candidate> candidates;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const int ni = blocks[b].ni(), nj = blocks[b].nj();
    auto at = [&](int i, int j) { return offset[b] + static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * static_cast<std::size_t>(j); };
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        if (i != 0 && j != 0 && i != ni - 1 && j != nj - 1) continue;
        double shortest = std::numeric_limits<double>::infinity();
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= ni || jj >= nj) continue;
          const double len = (xb[at(ii, jj)] - xb[at(i, j)]).norm();
          if (len > 0) shortest = std::min(shortest, len);
        }
        if (std::isfinite(shortest)) candidates.push_back({at(i, j), 1e-6 * shortest});
      }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& c) { return xb[a.point].x() < xb[c.point].x(); });
  DisjointSets sets(xb.size());
  for (std::size_t a = 0; a < candidates.size(); ++a)
    for (std::size_t c = a + 1; c < candidates.size() && xb[candidates[c].point].x() - xb[candidates[a].point].x() <= candidates[a].tolerance; ++c)
      if ((xb[candidates[c].point] - xb[candidates[a].point]).norm() <= std::min(candidates[a].tolerance, candidates[c].tolerance))
        sets.join(candidates[a].point, candidates[c].point);
  for (const PeriodicPair& pair : periodic) {
    auto name = [&](int patch) { return blocks[static_cast<std::size_t>(patch / 4)].name() + "." + side_name(static_cast<Side>(patch % 4)); };
    auto points = [&](int patch) {
      return side_points(blocks[static_cast<std::size_t>(patch / 4)], offset[static_cast<std::size_t>(patch / 4)], static_cast<Side>(patch % 4));
    };
    const std::vector<std::size_t> a = points(pair.patch_a), b = points(pair.patch_b);
    if (pair.patch_a == pair.patch_b || a.size() != b.size())
      throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + ": " +
                       (pair.patch_a == pair.patch_b ? std::string("a side cannot be its own partner")
                                                     : "they have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                                           " points; periodic sides need matching points"));
    Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < a.size(); ++k) {
      ca += xb[a[k]] / double(a.size()), cb += xb[b[k]] / double(b.size());
      if (k > 0) shortest = std::min({shortest, (xb[a[k]] - xb[a[k - 1]]).norm(), (xb[b[k]] - xb[b[k - 1]]).norm()});
    }
    const Eigen::Vector2d t = cb - ca;
    const double tolerance = 1e-6 * shortest;
    if (t.norm() <= tolerance) throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + " coincide: join them as an interface instead");
    for (std::size_t k = 0; k < a.size(); ++k) {
      std::size_t best = b[0];
      for (std::size_t q : b)
        if ((xb[a[k]] + t - xb[q]).norm() < (xb[a[k]] + t - xb[best]).norm()) best = q;
      if (!((xb[a[k]] + t - xb[best]).norm() <= tolerance)) {
        char text[200];
        std::snprintf(text, sizeof text, "point %zu of %s at (%g, %g), moved by the period (%g, %g), meets no point of %s (the nearest is %g away)", k,
                      name(pair.patch_a).c_str(), xb[a[k]].x(), xb[a[k]].y(), t.x(), t.y(), name(pair.patch_b).c_str(), (xb[a[k]] + t - xb[best]).norm());
        throw InputError("periodic sides " + name(pair.patch_a) + " and " + name(pair.patch_b) + " do not match: " + text);
      }
      sets.join(a[k], best);
    }
    periods_.push_back(t);
  }
  std::vector<std::size_t> id(xb.size(), std::numeric_limits<std::size_t>::max());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    BlockNodes bn{blocks[b].name(), blocks[b].ni(), blocks[b].nj(), {}, {}};
    bn.x.assign(xb.begin() + static_cast<long>(offset[b]), xb.begin() + static_cast<long>(offset[b + 1]));
    bn.node.resize(blocks[b].point_count());
    for (std::size_t n = 0; n < blocks[b].point_count(); ++n) {
      const std::size_t r = sets.root(offset[b] + n);
      if (id[r] == std::numeric_limits<std::size_t>::max()) {
        id[r] = x_.size();
        x_.push_back(xb[r]);
        owner_block_.push_back(static_cast<int>(b));
        owner_i_.push_back(static_cast<int>(n % static_cast<std::size_t>(bn.ni)));
        owner_j_.push_back(static_cast<int>(n / static_cast<std::size_t>(bn.ni)));
        multiplicity_.push_back(0);
      }
      bn.node[n] = id[r];
      ++multiplicity_[id[r]];
    }
    blocks_.push_back(std::move(bn));
  }
  shared_nodes_ = static_cast<std::size_t>(std::count_if(multiplicity_.begin(), multiplicity_.end(), [](int m) { return m > 1; }));
}

// Faces, volumes and boundary half edges, quadrilateral by quadrilateral. For the counter-clockwise
// edge c_k -> c_k+1 of a quadrilateral with centroid C and edge midpoint M, the dual face segment
// M -> C separates c_k from c_k+1 with area right_normal(M, C), oriented from c_k to c_k+1; on a
// boundary edge, c_k gets the outward half edge right_normal(x_k, M) and c_k+1 right_normal(M, x_k+1).
void DualMesh2d::build_duals() {
  std::unordered_map<std::uint64_t, std::size_t> face_of;
  // The edge from block b's point (i, j) to (i + di, j + dj), in the block's frame.
  auto make_face = [&](int b, int i, int j, int di, int dj) {
    const std::size_t a = node(b, i, j), c = node(b, i + di, j + dj);
    if (a == c) throw InputError(describe(a) + ": two neighbouring grid points coincide (a collapsed edge); the 2D solver needs cells of positive area");
    const Eigen::Vector2d &xa = local(b, i, j), &xc = local(b, i + di, j + dj);
    if (face_of.emplace(edge_key(a, c), faces_.size()).second) faces_.push_back({a, c, Eigen::Vector2d::Zero(), 0.5 * (xa + xc), xc - xa});
  };
  for (int b = 0; b < block_count(); ++b) {
    for (int j = 0; j < nj(b); ++j)
      for (int i = 0; i + 1 < ni(b); ++i) make_face(b, i, j, 1, 0);
    for (int j = 0; j + 1 < nj(b); ++j)
      for (int i = 0; i < ni(b); ++i) make_face(b, i, j, 0, 1);
  }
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
        const std::size_t corner[4] = {node(b, i, j), node(b, i + 1, j), node(b, i + 1, j + 1), node(b, i, j + 1)};  // counter-clockwise
        const Eigen::Vector2d x[4] = {local(b, i, j), local(b, i + 1, j), local(b, i + 1, j + 1), local(b, i, j + 1)};  // in the block's frame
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
          faces_[f].area += (faces_[f].a == p ? 1.0 : -1.0) * right_normal(m, c);
          ++quads_at_face[f];
          turning[f] += faces_[f].a == p ? 1 : -1;
          if (edge_side[k] >= 0) {
            const int patch = 4 * b + edge_side[k];
            half_edges.push_back({f, {p, patch, right_normal(xp, m)}, {next, patch, right_normal(m, xnext)}});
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
  std::map<std::pair<std::size_t, int>, Eigen::Vector2d> area;
  for (const HalfEdges& h : half_edges)
    if (quads_at_face[h.face] == 1)
      for (const BoundaryFace& e : {h.first, h.second}) {
        auto [it, fresh] = area.emplace(std::pair{e.node, e.patch}, e.area);
        if (!fresh) it->second += e.area;
      }
  boundary_start_.assign(nodes() + 1, 0);
  for (const auto& [key, a] : area) {
    boundary_.push_back({key.first, key.second, a});
    ++boundary_start_[key.first + 1];
  }
  std::partial_sum(boundary_start_.begin(), boundary_start_.end(), boundary_start_.begin());
}

void DualMesh2d::add_metric_stencil(int b, int i, int j, bool second_order_boundary,
                                    std::vector<std::pair<std::size_t, Eigen::Vector2d>>& w) const {
  // d/d(xi) along (di, dj) as weights on nodes: central inside and across joined sides; one-sided on
  // the domain's boundary, two points (first order) or three, (-3 f0 + 4 f1 - f2) / 2 (second order).
  // Each term: node, weight, and its position relative to this node (the weights sum to zero):
  // the block's own points in its frame, a point across a joined side by the edge vector to it.
  struct Term {
    std::size_t node;
    double weight;
    Eigen::Vector2d at;
  };
  using Difference = std::vector<Term>;
  const std::size_t self = node(b, i, j);
  const Eigen::Vector2d& origin = local(b, i, j);
  auto own = [&](int ii, int jj, double weight) { return Term{node(b, ii, jj), weight, local(b, ii, jj) - origin}; };
  auto difference = [&](int di, int dj) -> Difference {
    const int count = di ? ni(b) : nj(b), at = di ? i : j;
    // Across a joined side the grid line continues into the other block (an interface, a seam).
    const std::size_t below_across = at > 0 ? kNone : across(self, di ? 0 : 2), above_across = at < count - 1 ? kNone : across(self, di ? 1 : 3);
    const bool has_below = at > 0 || below_across != kNone, has_above = at < count - 1 || above_across != kNone;
    auto below = [&] { return at > 0 ? own(i - di, j - dj, -0.5) : Term{below_across, -0.5, offset_to(self, below_across)}; };
    auto above = [&] { return at < count - 1 ? own(i + di, j + dj, 0.5) : Term{above_across, 0.5, offset_to(self, above_across)}; };
    if (has_below && has_above) return {above(), below()};
    const bool three = second_order_boundary && count >= 3;
    if (!has_below && three) return {own(i, j, -1.5), own(i + di, j + dj, 2.0), own(i + 2 * di, j + 2 * dj, -0.5)};
    if (!has_above && three) return {own(i, j, 1.5), own(i - di, j - dj, -2.0), own(i - 2 * di, j - 2 * dj, 0.5)};
    if (!has_below) {
      Term t = above();
      t.weight = 1.0;
      return {t, own(i, j, -1.0)};
    }
    Term t = below();
    t.weight = -1.0;
    return {own(i, j, 1.0), t};
  };
  auto apply = [&](const Difference& d) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Term& t : d) sum += t.weight * t.at;
    return sum;
  };
  const Difference dxi = difference(1, 0), deta = difference(0, 1);
  const Eigen::Vector2d xi = apply(dxi), eta = apply(deta);
  // Metric cofactors (2D): S^xi = (y_eta, -x_eta), S^eta = (-y_xi, x_xi), J = x_xi y_eta - x_eta y_xi.
  const Eigen::Vector2d s_xi(eta.y(), -eta.x()), s_eta(-xi.y(), xi.x());
  const double jac = xi.x() * eta.y() - eta.x() * xi.y();
  auto add = [&](std::size_t m, const Eigen::Vector2d& c) {
    for (auto& [k, v] : w)
      if (k == m) {
        v += c;
        return;
      }
    w.push_back({m, c});
  };
  for (const auto& [d, s] : {std::pair{dxi, s_xi}, {deta, s_eta}})
    for (const Term& t : d) add(t.node, t.weight * s / jac);
}

Eigen::Vector2d DualMesh2d::offset_to(std::size_t n, std::size_t m) const {
  for (const Neighbour& k : neighbours_[n])
    if (k.node == m) return k.offset;
  throw std::logic_error(describe(m) + " is not an edge neighbour of " + describe(n));
}

// Weighted least squares over the edge neighbours m of n (weights 1/|d|^2, d = x_m - x_n):
// grad = A^-1 sum w d (phi_m - phi_n), A = sum w d d^T; exact for linear phi.
void DualMesh2d::add_least_squares_stencil(std::size_t n, std::vector<std::pair<std::size_t, Eigen::Vector2d>>& w) const {
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  for (const Neighbour& m : neighbours_[n]) a += m.offset * m.offset.transpose() / m.offset.squaredNorm();
  const Eigen::Matrix2d inv = a.inverse();
  Eigen::Vector2d self = Eigen::Vector2d::Zero();
  for (const Neighbour& m : neighbours_[n]) {
    const Eigen::Vector2d c = inv * m.offset / m.offset.squaredNorm();
    w.push_back({m.node, c});
    self -= c;
  }
  w.push_back({n, self});
}

std::size_t DualMesh2d::across(std::size_t n, int direction) const {
  const auto it = across_.find(4 * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(direction));
  return it == across_.end() ? kNone : it->second;
}

// For a node joined to one other block point (an interface, a seam): where a step of the owner
// block's grid line leaves the block, its continuation is the edge neighbour in the other block most
// nearly opposite to the step into the block (at more than 120 degrees from it); there is none on
// the domain's boundary.
void DualMesh2d::find_across() {
  for (std::size_t n = 0; n < nodes(); ++n) {
    if (multiplicity_[n] != 2) continue;
    const int b = owner_block_[n], i = owner_i_[n], j = owner_j_[n];
    std::vector<std::size_t> own;
    for (const auto& [di, dj] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}})
      if (i + di >= 0 && j + dj >= 0 && i + di < ni(b) && j + dj < nj(b)) own.push_back(node(b, i + di, j + dj));
    const int steps[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (int direction = 0; direction < 4; ++direction) {
      const int di = steps[direction][0], dj = steps[direction][1];
      const bool leaves = i + di < 0 || j + dj < 0 || i + di >= ni(b) || j + dj >= nj(b);
      if (!leaves || i - di < 0 || j - dj < 0 || i - di >= ni(b) || j - dj >= nj(b)) continue;
      const Eigen::Vector2d inward = (local(b, i - di, j - dj) - local(b, i, j)).normalized();
      double best = -0.5;
      std::size_t found = kNone;
      for (const Neighbour& m : neighbours_[n]) {
        if (std::find(own.begin(), own.end(), m.node) != own.end()) continue;
        const double c = m.offset.normalized().dot(inward);
        if (c < best) best = c, found = m.node;
      }
      if (found != kNone) across_[4 * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(direction)] = found;
    }
  }
}

void DualMesh2d::build_gradients() {
  neighbours_.assign(nodes(), {});
  for (const DualFace& f : faces_) {
    neighbours_[f.a].push_back({f.b, f.edge});
    neighbours_[f.b].push_back({f.a, -f.edge});
  }
  find_across();
  grad_start_.assign(1, 0);
  std::vector<std::pair<std::size_t, Eigen::Vector2d>> w;
  for (std::size_t n = 0; n < nodes(); ++n) {
    w.clear();
    if (multiplicity_[n] <= 2) add_metric_stencil(owner_block_[n], owner_i_[n], owner_j_[n], false, w);
    else add_least_squares_stencil(n, w);
    for (const auto& [m, c] : w) {
      grad_col_.push_back(m);
      grad_weight_.push_back(c);
    }
    grad_start_.push_back(grad_col_.size());
  }
  // Boundary nodes: their three-point wall stencils, made once (the forces use them every step).
  for (const BoundaryFace& e : boundary_) {
    auto [it, fresh] = wall_stencils_.try_emplace(e.node);
    if (!fresh) continue;
    if (multiplicity_[e.node] > 2) it->second = gradient_stencil(e.node);
    else add_metric_stencil(owner_block_[e.node], owner_i_[e.node], owner_j_[e.node], true, it->second);
  }
}

std::vector<Eigen::Vector2d> DualMesh2d::gradient(const std::vector<double>& phi) const {
  std::vector<Eigen::Vector2d> g(nodes());
  for (std::size_t n = 0; n < nodes(); ++n) {
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (std::size_t e = grad_start_[n]; e < grad_start_[n + 1]; ++e) s += grad_weight_[e] * phi[grad_col_[e]];
    g[n] = s;
  }
  return g;
}

void DualMesh2d::gradient(const std::vector<double>& phi, const std::vector<std::size_t>& at, std::vector<Eigen::Vector2d>& out) const {
  out.resize(nodes());
  for (std::size_t n : at) {
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (std::size_t e = grad_start_[n]; e < grad_start_[n + 1]; ++e) s += grad_weight_[e] * phi[grad_col_[e]];
    out[n] = s;
  }
}

const std::vector<std::pair<std::size_t, Eigen::Vector2d>>& DualMesh2d::wall_gradient_stencil(std::size_t n) const {
  const auto it = wall_stencils_.find(n);
  if (it == wall_stencils_.end()) throw std::logic_error(describe(n) + " is not on the domain's boundary");
  return it->second;
}

std::vector<std::pair<std::size_t, Eigen::Vector2d>> DualMesh2d::gradient_stencil(std::size_t n) const {
  std::vector<std::pair<std::size_t, Eigen::Vector2d>> w;
  for (std::size_t e = grad_start_[n]; e < grad_start_[n + 1]; ++e) w.push_back({grad_col_[e], grad_weight_[e]});
  return w;
}

}  // namespace towtank
