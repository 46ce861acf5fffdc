#pragma once
// The trilinear map of one hexahedral cell (bilinear for a planar block) and its inverse.
//
// Corners in the order of ARCHITECTURE.md: c = 0..7 is (i,j,k), (i+1,j,k), (i,j+1,k), (i+1,j+1,k),
// then the same at k+1; corner c sits at the parametric point (a, b, d) = (c & 1, (c >> 1) & 1, c >> 2):
//   x(xi, eta, zeta) = sum_c N_c X_c,   N_c = (a ? xi : 1 - xi) (b ? eta : 1 - eta) (d ? zeta : 1 - zeta).
// The weights of a receptor are N_c at the parametric point of the receptor in its donor cell; they
// reproduce any function linear in (x, y, z) exactly because sum_c N_c = 1 and sum_c N_c X_c = x.
// A planar cell uses corners 0..3 and (x, y) only; its weights 4..7 are zero.
#include <Eigen/Core>
#include <array>

#include "shared/structured_block.hpp"

namespace towtank::connectivity {

using CellWeights = std::array<double, 8>;

// The grid point of corner c of the cell whose lower corner is `cell`.
inline IJK cell_corner(const IJK& cell, int c) { return {cell.i + (c & 1), cell.j + ((c >> 1) & 1), cell.k + (c >> 2)}; }

struct CellCorners {
  std::array<Eigen::Vector3d, 8> x;
  bool planar = false;
};

CellWeights trilinear_weights(const Eigen::Vector3d& xi, bool planar);
Eigen::Vector3d trilinear_point(const CellCorners& cell, const Eigen::Vector3d& xi);

struct Inversion {
  Eigen::Vector3d xi{0.5, 0.5, 0.5};
  bool converged = false;
};

// Newton's method on x(xi) = p from the cell centre (or from `start`, e.g. the last assembly's xi), at most 30 iterations, converged once a
// parametric step is below 1e-8 (relative to the cell size; the quadratic convergence puts the
// next step below 1e-16, which the tests check through exact linear interpolation); when the plain iteration
// fails (a strongly distorted cell) a damped Newton iteration with backtracking on |x(xi) - p| is
// tried. Iterates are kept within [-1.5, 2.5] so that the result of a point outside the cell still
// says in which direction to walk.
Inversion invert_trilinear(const CellCorners& cell, const Eigen::Vector3d& p, const Eigen::Vector3d* start = nullptr);
// The plain Newton iteration alone, stopped after two iterations when the iterate lies well outside
// the cell: what a cell walk uses to find its direction.
Inversion newton_trilinear(const CellCorners& cell, const Eigen::Vector3d& p, const Eigen::Vector3d* start = nullptr);

// Whether xi lies in the unit cell, up to `tolerance` (parametric units).
bool inside_unit_cell(const Eigen::Vector3d& xi, bool planar, double tolerance = 1e-10);

// |det(dx/dxi)| at the cell centre: the cell volume (area when planar) to second order.
double cell_measure(const CellCorners& cell);

}  // namespace towtank::connectivity
