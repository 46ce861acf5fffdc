#include "suggar_like/grid_locator.hpp"

#include <nanoflann.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace towtank::connectivity {

namespace {
constexpr int kHintSteps = 24;
constexpr int kTreeSteps = 64;
constexpr double kInsideTolerance = 1e-10;
}  // namespace

// nanoflann reads the block's coordinate arrays in place: no copy of the points.
struct GridLocator::Tree {
  struct Points {
    const StructuredBlock& b;
    std::size_t kdtree_get_point_count() const { return b.point_count(); }
    double kdtree_get_pt(std::size_t n, std::size_t axis) const {
      return axis == 0 ? b.x()[n] : (axis == 1 ? b.y()[n] : b.z()[n]);
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 3, std::uint32_t>;
  Points points;
  Index index;
  explicit Tree(const StructuredBlock& b) : points{b}, index(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index.buildIndex();
  }
};

GridLocator::GridLocator(const StructuredBlock& block, bool periodic_j)
    : block_(block), periodic_j_(periodic_j), planar_(block.is_planar()) {
  cells_ = {std::max(block.ni() - 1, 1), std::max(block.nj() - 1, 1), planar_ ? 1 : std::max(block.nk() - 1, 1)};
  const auto box = block.bounding_box();
  const double pad = 1e-9 * std::max(1.0, (box[1] - box[0]).norm());
  box_lo_ = box[0] - Eigen::Vector3d::Constant(pad);
  box_hi_ = box[1] + Eigen::Vector3d::Constant(pad);
  // The finest cell and the largest cell size, in parallel over k.
  double finest = std::numeric_limits<double>::infinity(), largest = 0;
  const int corners_per_cell = planar_ ? 4 : 8;
#pragma omp parallel for schedule(static) reduction(min : finest) reduction(max : largest)
  for (int k = 0; k < cells_[2]; ++k)
    for (int j = 0; j < cells_[1]; ++j)
      for (int i = 0; i < cells_[0]; ++i) {
        const CellCorners c = corners({i, j, k});
        finest = std::min(finest, connectivity::cell_measure(c));
        // A point of the cell is a convex combination of its corners, so within max |X_q - X_0| of corner 0.
        for (int q = 1; q < corners_per_cell; ++q) largest = std::max(largest, (c.x[q] - c.x[0]).norm());
      }
  min_measure_ = finest;
  max_diameter_ = largest;
}

GridLocator::~GridLocator() = default;

bool GridLocator::in_box(const Eigen::Vector3d& p) const {
  const int n = planar_ ? 2 : 3;
  for (int a = 0; a < n; ++a)
    if (p[a] < box_lo_[a] || p[a] > box_hi_[a]) return false;
  return true;
}

CellCorners GridLocator::corners(const IJK& c) const {
  CellCorners cell;
  cell.planar = planar_;
  const int n = planar_ ? 4 : 8;
  for (int q = 0; q < n; ++q) {
    const IJK p = cell_corner(c, q);
    cell.x[q] = block_.point(p.i, p.j, p.k);
  }
  return cell;
}

double GridLocator::point_measure(int i, int j, int k) const {
  auto diff = [&](int axis) {
    std::array<int, 3> lo{i, j, k}, hi{i, j, k};
    const int n = block_.dims()[axis];
    if (n < 2) return Eigen::Vector3d(Eigen::Vector3d::UnitZ());
    if (lo[axis] > 0) --lo[axis];
    if (hi[axis] < n - 1) ++hi[axis];
    const double span = hi[axis] - lo[axis];
    return Eigen::Vector3d((block_.point(hi[0], hi[1], hi[2]) - block_.point(lo[0], lo[1], lo[2])) / span);
  };
  Eigen::Matrix3d J;
  J.col(0) = diff(0);
  J.col(1) = diff(1);
  J.col(2) = planar_ ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : diff(2);
  return std::abs(J.determinant());
}

bool GridLocator::move(IJK& c, const Eigen::Vector3d& xi) const {
  const IJK before = c;
  std::array<int, 3> idx{c.i, c.j, c.k};
  const int axes = planar_ ? 2 : 3;
  for (int a = 0; a < axes; ++a) {
    int d = 0;
    if (xi[a] < -kInsideTolerance) d = xi[a] < -1 ? -2 : -1;
    if (xi[a] > 1 + kInsideTolerance) d = xi[a] > 2 ? 2 : 1;
    idx[a] += d;
    if (a == 1 && periodic_j_) {
      idx[a] = ((idx[a] % cells_[1]) + cells_[1]) % cells_[1];
    } else {
      idx[a] = std::clamp(idx[a], 0, cells_[a] - 1);
    }
  }
  c = {idx[0], idx[1], idx[2]};
  return !(c == before);
}

// Inside the unit cell, or outside it by at most `slack` only across physical faces of the block.
bool GridLocator::inside_with_slack(const IJK& c, const Eigen::Vector3d& xi, double slack) const {
  const std::array<int, 3> idx{c.i, c.j, c.k};
  for (int a = 0; a < (planar_ ? 2 : 3); ++a) {
    const std::size_t u = static_cast<std::size_t>(a);
    if (xi[a] >= -kInsideTolerance && xi[a] <= 1 + kInsideTolerance) continue;
    const bool low = xi[a] < 0 && xi[a] >= -slack && idx[u] == 0 && physical_[2 * u];
    const bool high = xi[a] > 1 && xi[a] <= 1 + slack && idx[u] == cells_[u] - 1 && physical_[2 * u + 1];
    if (!low && !high) return false;
  }
  return true;
}

std::optional<CellHit> GridLocator::walk(const Eigen::Vector3d& p, IJK c, int max_steps, const Eigen::Vector3d* xi0, double slack) const {
  for (int step = 0; step < max_steps; ++step) {
    Inversion inv = newton_trilinear(corners(c), p, step == 0 ? xi0 : nullptr);
    // Far from the cell the clamped iteration need not converge, but it points the way; near the
    // cell a failed plain iteration (a distorted cell) gets the damped one.
    if (!inv.converged && inside_unit_cell(inv.xi, planar_, 0.1)) inv = invert_trilinear(corners(c), p);
    if (inv.converged && inside_unit_cell(inv.xi, planar_, kInsideTolerance)) return CellHit{c, inv.xi};
    if (!move(c, inv.xi)) return slack > 0 && inv.converged && inside_with_slack(c, inv.xi, slack) ? std::optional(CellHit{c, inv.xi}) : std::nullopt;
  }
  return std::nullopt;
}

void GridLocator::build_tree() const {
  std::call_once(tree_once_, [this] { tree_ = std::make_unique<Tree>(block_); });
}

IJK GridLocator::nearest_point(const Eigen::Vector3d& p, double& distance) const {
  build_tree();
  std::uint32_t n = 0;
  double d2 = 0;
  const double q[3] = {p[0], p[1], planar_ ? block_.z()[0] : p[2]};
  tree_->index.knnSearch(q, 1, &n, &d2);
  distance = std::sqrt(d2);
  return block_.ijk(n);
}

std::optional<CellHit> GridLocator::locate(const Eigen::Vector3d& p, const IJK* hint, const Eigen::Vector3d* hint_xi,
                                           double* nearest_distance, double slack) const {
  if (nearest_distance) *nearest_distance = -1;
  if (!in_box(p)) return std::nullopt;
  if (hint != nullptr)
    if (auto hit = walk(p, *hint, kHintSteps, hint_xi, slack)) return hit;
  double distance = 0;
  const IJK n = nearest_point(p, distance);
  if (nearest_distance) *nearest_distance = distance;
  // In a cell, p is within max_diameter_ of the cell's corner 0, so of some grid point.
  if (distance > max_diameter_) return std::nullopt;
  // The nearest point is a corner of up to eight cells; start from the one it is the lower corner
  // of, then from the one it is the upper corner of.
  auto clamp_cell = [&](int i, int j, int k) {
    return IJK{std::clamp(i, 0, cells_[0] - 1), std::clamp(j, 0, cells_[1] - 1), std::clamp(k, 0, cells_[2] - 1)};
  };
  const IJK up = clamp_cell(n.i, n.j, n.k), down = clamp_cell(n.i - 1, n.j - 1, n.k - 1);
  if (auto hit = walk(p, up, kTreeSteps, nullptr, slack)) return hit;
  if (!(down == up))
    if (auto hit = walk(p, down, kTreeSteps, nullptr, slack)) return hit;
  return std::nullopt;
}

}  // namespace towtank::connectivity
