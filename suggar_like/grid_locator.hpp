#pragma once
// Donor search in one structured block: which cell contains a point, and where in it.
//
// A search walks the cells from a starting cell: invert the cell's trilinear map (Newton), and
// when the parametric point lies outside the unit cell, step towards it (up to two cells per axis
// and step) until the cell contains the point or the walk leaves the block. The start is a hint
// (the donor of the previous point, or of the same point at the last assembly) and, when that walk
// fails, the cell at the grid point nearest to the query (a k-d tree over the grid points,
// nanoflann, built on first use). Across an O-grid seam (j_min == j_max) the walk wraps around.
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <optional>

#include "shared/structured_block.hpp"
#include "suggar_like/trilinear_cell.hpp"

namespace towtank::connectivity {

struct CellHit {
  IJK cell;  // the lower corner of the donor cell
  Eigen::Vector3d xi;
};

class GridLocator {
 public:
  GridLocator(const StructuredBlock& block, bool periodic_j);
  ~GridLocator();
  GridLocator(const GridLocator&) = delete;
  GridLocator& operator=(const GridLocator&) = delete;

  // `p` in the block's stored coordinates; `hint`, when given, a cell to start from, and `hint_xi`
  // where in that cell to start Newton's iteration.
  // A point farther from every grid point than the largest cell size (max over cells of the
  // distance from corner 0 to another corner) lies in no cell: such a
  // query stops after the k-d tree; `nearest_distance`, when given, receives that distance (or -1
  // when the tree was not asked), a lower bound a re-assembly can reuse (it is 1-Lipschitz in p).
  // `boundary_slack` > 0: a point up to that much (in parametric units) outside a cell across one
  // of the faces set_physical_faces names is in that cell (its xi a slight extrapolation): a
  // point on a curved wall that two grids discretise by different chords (overlapping patches of
  // one surface) lies outside the other grid's chords on a concave wall.
  std::optional<CellHit> locate(const Eigen::Vector3d& p, const IJK* hint = nullptr, const Eigen::Vector3d* hint_xi = nullptr,
                                double* nearest_distance = nullptr, double boundary_slack = 0) const;
  // The block's faces (i_min .. k_max) that bound the domain (walls): where boundary_slack applies.
  void set_physical_faces(const std::array<bool, 6>& faces) { physical_ = faces; }
  double max_cell_diameter() const { return max_diameter_; }

  CellCorners corners(const IJK& cell) const;
  double cell_measure(const IJK& cell) const { return connectivity::cell_measure(corners(cell)); }
  // |det(dx/d(i,j,k))| at a grid point from index differences (one-sided at the block's faces).
  double point_measure(int i, int j, int k) const;
  double min_cell_measure() const { return min_measure_; }
  bool in_box(const Eigen::Vector3d& p) const;
  void build_tree() const;  // done on first need; call ahead to build the trees of many grids in parallel
  int cells(int axis) const { return cells_[axis]; }
  const StructuredBlock& block() const { return block_; }

 private:
  struct Tree;
  std::optional<CellHit> walk(const Eigen::Vector3d& p, IJK start, int max_steps, const Eigen::Vector3d* xi0 = nullptr, double slack = 0) const;
  bool inside_with_slack(const IJK& c, const Eigen::Vector3d& xi, double slack) const;
  IJK nearest_point(const Eigen::Vector3d& p, double& distance) const;
  bool move(IJK& c, const Eigen::Vector3d& xi) const;

  const StructuredBlock& block_;
  bool periodic_j_;
  bool planar_;
  std::array<int, 3> cells_;
  Eigen::Vector3d box_lo_, box_hi_;
  double min_measure_ = 0;
  double max_diameter_ = 0;
  std::array<bool, 6> physical_{};
  mutable std::once_flag tree_once_;
  mutable std::unique_ptr<Tree> tree_;
};

}  // namespace towtank::connectivity
