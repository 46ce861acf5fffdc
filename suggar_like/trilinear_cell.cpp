#include "suggar_like/trilinear_cell.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace towtank::connectivity {
namespace {

constexpr int kMaxNewton = 30;
constexpr int kMaxDamped = 60;
constexpr double kStepTolerance = 1e-13;
// Newton converges quadratically: once a step is below this, the next would be below 1e-16.
constexpr double kFinalStep = 1e-8;

int corner_count(bool planar) { return planar ? 4 : 8; }

// The map in monomial form, x = c0 + c1 xi + c2 eta + c3 zeta + c4 xi eta + c5 xi zeta
// + c6 eta zeta + c7 xi eta zeta, so that x and dx/dxi cost a few multiply-adds.
struct Monomials {
  std::array<Eigen::Vector3d, 8> c;
  bool planar;
  explicit Monomials(const CellCorners& cell) : planar(cell.planar) {
    const auto& X = cell.x;
    c[0] = X[0];
    c[1] = X[1] - X[0];
    c[2] = X[2] - X[0];
    c[4] = X[3] - X[2] - X[1] + X[0];
    if (planar) {
      c[3] = c[5] = c[6] = c[7] = Eigen::Vector3d::Zero();
      return;
    }
    c[3] = X[4] - X[0];
    c[5] = X[5] - X[4] - X[1] + X[0];
    c[6] = X[6] - X[4] - X[2] + X[0];
    c[7] = X[7] - X[6] - X[5] - X[3] + X[4] + X[2] + X[1] - X[0];
  }
  Eigen::Vector3d point(const Eigen::Vector3d& q) const {
    return c[0] + q[0] * c[1] + q[1] * c[2] + q[2] * c[3] + q[0] * q[1] * c[4] + q[0] * q[2] * c[5] + q[1] * q[2] * c[6] +
           q[0] * q[1] * q[2] * c[7];
  }
  // dx/dxi as columns; for a planar cell the third column is e_z, so that the 3x3 system stays
  // regular and zeta stays at 0.
  Eigen::Matrix3d jacobian(const Eigen::Vector3d& q) const {
    Eigen::Matrix3d J;
    J.col(0) = c[1] + q[1] * c[4] + q[2] * c[5] + q[1] * q[2] * c[7];
    J.col(1) = c[2] + q[0] * c[4] + q[2] * c[6] + q[0] * q[2] * c[7];
    if (planar) {
      J.row(2).setZero();
      J.col(2) = Eigen::Vector3d::UnitZ();
    } else {
      J.col(2) = c[3] + q[0] * c[5] + q[1] * c[6] + q[0] * q[1] * c[7];
    }
    return J;
  }
};

Eigen::Matrix3d jacobian(const CellCorners& cell, const Eigen::Vector3d& xi) { return Monomials(cell).jacobian(xi); }

Eigen::Vector3d residual(const CellCorners& cell, const Eigen::Vector3d& xi, const Eigen::Vector3d& p) {
  Eigen::Vector3d r = trilinear_point(cell, xi) - p;
  if (cell.planar) r[2] = 0;
  return r;
}

Eigen::Vector3d keep_near(Eigen::Vector3d xi, bool planar) {
  for (int a = 0; a < 3; ++a) xi[a] = std::clamp(xi[a], -1.5, 2.5);
  if (planar) xi[2] = 0;
  return xi;
}

// J^-1 r by cross products (rows of J^-1 are (b x c, c x a, a x b) / det for columns a, b, c);
// false when J is singular.
bool solve3(const Eigen::Matrix3d& J, const Eigen::Vector3d& r, Eigen::Vector3d& out) {
  const Eigen::Vector3d a = J.col(0), b = J.col(1), c = J.col(2);
  const Eigen::Vector3d bc = b.cross(c), ca = c.cross(a), ab = a.cross(b);
  const double det = a.dot(bc);
  if (!(std::abs(det) > 0)) return false;
  out = Eigen::Vector3d(bc.dot(r), ca.dot(r), ab.dot(r)) / det;
  return out.allFinite();
}

// `bail_outside`: give up after the second iteration when the iterate is clearly outside the
// cell; its direction is all a walk needs.
Inversion plain_newton(const CellCorners& cell, const Eigen::Vector3d& p, bool bail_outside, const Eigen::Vector3d* start) {
  const Monomials m(cell);
  Inversion r;
  if (start) r.xi = keep_near(*start, cell.planar);
  if (cell.planar) r.xi[2] = 0;
  for (int it = 0; it < kMaxNewton; ++it) {
    Eigen::Vector3d res = m.point(r.xi) - p;
    if (cell.planar) res[2] = 0;
    Eigen::Vector3d step;
    if (!solve3(m.jacobian(r.xi), res, step)) return r;
    r.xi = keep_near(r.xi - step, cell.planar);
    const double size = step.cwiseAbs().maxCoeff();
    if (size < kFinalStep) {
      r.converged = true;
      return r;
    }
    if (bail_outside && it >= 1 && !inside_unit_cell(r.xi, cell.planar, 0.5)) return r;
  }
  return r;
}

Inversion damped_newton(const CellCorners& cell, const Eigen::Vector3d& p) {
  Inversion r;
  if (cell.planar) r.xi[2] = 0;
  double norm = residual(cell, r.xi, p).norm();
  for (int it = 0; it < kMaxDamped; ++it) {
    Eigen::Vector3d step;
    if (!solve3(jacobian(cell, r.xi), residual(cell, r.xi, p), step)) return r;
    double lambda = 1;
    Eigen::Vector3d trial = keep_near(r.xi - step, cell.planar);
    while (residual(cell, trial, p).norm() > norm && lambda > 1e-4) {
      lambda *= 0.5;
      trial = keep_near(r.xi - lambda * step, cell.planar);
    }
    const double moved = (trial - r.xi).cwiseAbs().maxCoeff();
    r.xi = trial;
    norm = residual(cell, r.xi, p).norm();
    if (moved < kStepTolerance) {
      r.converged = lambda == 1;
      return r;
    }
  }
  return r;
}

}  // namespace

CellWeights trilinear_weights(const Eigen::Vector3d& xi, bool planar) {
  CellWeights w{};
  for (int c = 0; c < corner_count(planar); ++c) {
    const int a = c & 1, b = (c >> 1) & 1, d = c >> 2;
    const double fz = planar ? 1.0 : (d ? xi[2] : 1 - xi[2]);
    w[c] = (a ? xi[0] : 1 - xi[0]) * (b ? xi[1] : 1 - xi[1]) * fz;
  }
  return w;
}

Eigen::Vector3d trilinear_point(const CellCorners& cell, const Eigen::Vector3d& xi) {
  const CellWeights w = trilinear_weights(xi, cell.planar);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int c = 0; c < corner_count(cell.planar); ++c) x += w[c] * cell.x[c];
  return x;
}

Inversion newton_trilinear(const CellCorners& cell, const Eigen::Vector3d& p, const Eigen::Vector3d* start) {
  return plain_newton(cell, p, true, start);
}

Inversion invert_trilinear(const CellCorners& cell, const Eigen::Vector3d& p, const Eigen::Vector3d* start) {
  Inversion r = plain_newton(cell, p, false, start);
  if (r.converged) return r;
  return damped_newton(cell, p);
}

bool inside_unit_cell(const Eigen::Vector3d& xi, bool planar, double tolerance) {
  const int n = planar ? 2 : 3;
  for (int a = 0; a < n; ++a)
    if (xi[a] < -tolerance || xi[a] > 1 + tolerance) return false;
  return true;
}

double cell_measure(const CellCorners& cell) {
  return std::abs(jacobian(cell, Eigen::Vector3d(0.5, 0.5, cell.planar ? 0.0 : 0.5)).determinant());
}

}  // namespace towtank::connectivity
