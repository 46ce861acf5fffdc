#pragma once
// The closed surface of one body, from the wall faces of its grids, and the inside test that cuts
// holes.
//
// Wall faces become triangles (two per quad; a planar assembly's walls are line segments).
// Points that coincide (block edges, O-grid seams, the poles of a sphere) are merged, so that
// neighbouring facets share their vertices exactly, and degenerate facets are dropped. A half body
// is closed by its mirror image in the symmetry plane of its grids. The surface must then close:
// every edge is used by an even number of facets (every vertex by two segments); when it does
// not, the error names the object, the number of open edges and where the first one is.
//
// Inside test: the parity of the crossings of the ray from p along +x with the surface. A ray
// through an edge or vertex is decided by a symbolic perturbation in the canonical order of the
// edge's vertex numbers, so a point is counted once by exactly one of the facets sharing that
// edge. Facets are binned on a uniform (y, z) grid so a query visits only the facets above it.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "suggar_like/assembly.hpp"

namespace towtank::connectivity {

class BodySurface {
 public:
  // The walls of object `object`: every Wall face of the grids in `grids`, mirrored in the plane of
  // their Symmetry faces when there are any. Coordinates are the grids' stored ones.
  static BodySurface from_walls(const std::string& object, const std::vector<const AssemblyGrid*>& grids,
                                const std::string& source);

  bool contains(const Eigen::Vector3d& p) const;
  bool planar() const { return planar_; }
  std::size_t facet_count() const { return facets_.size() / (planar_ ? 2 : 3); }
  std::array<Eigen::Vector3d, 2> bounding_box() const { return {lo_, hi_}; }

 private:
  bool contains_3d(const Eigen::Vector3d& p) const;
  bool contains_2d(const Eigen::Vector3d& p) const;
  void build_bins();
  int bin_of(double v, int axis) const;

  bool planar_ = false;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::uint32_t> facets_;  // 3 (or 2) vertex numbers each
  Eigen::Vector3d lo_, hi_;
  // Bins over (y, z) (over y alone when planar): CSR lists of facet numbers.
  std::array<int, 2> bins_{1, 1};
  std::vector<std::uint32_t> bin_start_, bin_facets_;
};

}  // namespace towtank::connectivity
