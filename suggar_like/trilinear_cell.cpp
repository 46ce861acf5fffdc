#include "suggar_like/trilinear_cell.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace towtank::connectivity {
namespace {

constexpr int kMaxNewton = 30;
constexpr int kMaxDamped = 60;
constexpr double kStepTolerance = 1e-13;

int corner_count(bool planar) { return planar ? 4 : 8; }

// dx/dxi as columns (xi, eta, zeta); for a planar cell the third column is e_z so that the
// 3x3 system stays regular and zeta stays at 0.
Eigen::Matrix3d jacobian(const CellCorners& cell, const Eigen::Vector3d& xi) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  const int n = corner_count(cell.planar);
  for (int c = 0; c < n; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, d = c >> 2;
    const double fx = a ? xi[0] : 1 - xi[0], fy = b ? xi[1] : 1 - xi[1];
    const double fz = cell.planar ? 1.0 : (d ? xi[2] : 1 - xi[2]);
    const double sx = a ? 1 : -1, sy = b ? 1 : -1, sz = d ? 1 : -1;
    J.col(0) += sx * fy * fz * cell.x[c];
    J.col(1) += sy * fx * fz * cell.x[c];
    if (!cell.planar) J.col(2) += sz * fx * fy * cell.x[c];
  }
  if (cell.planar) {
    J.row(2).setZero();
    J.col(2) = Eigen::Vector3d::UnitZ();
  }
  return J;
}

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

Inversion plain_newton(const CellCorners& cell, const Eigen::Vector3d& p) {
  Inversion r;
  if (cell.planar) r.xi[2] = 0;
  for (int it = 0; it < kMaxNewton; ++it) {
    const Eigen::Matrix3d J = jacobian(cell, r.xi);
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(J);
    if (!(std::abs(J.determinant()) > 0)) return r;
    const Eigen::Vector3d step = lu.solve(residual(cell, r.xi, p));
    if (!step.allFinite()) return r;
    r.xi = keep_near(r.xi - step, cell.planar);
    if (step.cwiseAbs().maxCoeff() < kStepTolerance) {
      r.converged = true;
      return r;
    }
  }
  return r;
}

Inversion damped_newton(const CellCorners& cell, const Eigen::Vector3d& p) {
  Inversion r;
  if (cell.planar) r.xi[2] = 0;
  double norm = residual(cell, r.xi, p).norm();
  for (int it = 0; it < kMaxDamped; ++it) {
    const Eigen::Matrix3d J = jacobian(cell, r.xi);
    if (!(std::abs(J.determinant()) > 0)) return r;
    const Eigen::Vector3d step = J.partialPivLu().solve(residual(cell, r.xi, p));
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

Inversion newton_trilinear(const CellCorners& cell, const Eigen::Vector3d& p) { return plain_newton(cell, p); }

Inversion invert_trilinear(const CellCorners& cell, const Eigen::Vector3d& p) {
  Inversion r = plain_newton(cell, p);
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
