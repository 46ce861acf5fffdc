#pragma once
// The velocity of a rigidly moving grid (seed paper Eq. 57):
//   dx/dt = (1.5 x^(n+1) - 2 x^n + 0.5 x^(n-1)) / dt     (BDF2; (x^(n+1) - x^n) / dt on a first step)
// for every point of a block placed by rigid transforms T^(n+1), T^n, T^(n-1). In terms of a
// point's position x now, that is an affine field A (x - c) + v_c, with
//   A = sum_k c_k R^k (R^(n+1))^T / dt,   v_c = sum_k c_k T^k(c_ref) / dt,
// c the block's centre now. A is skew only to O(dt^2) when the block turns, and its trace, the
// field's divergence, would be a volume change a rigid dual cell does not have. The grid therefore
// moves with the rigid part of it,
//   v_g(x) = v_c + omega x (x - c),   omega from (A - A^T) / 2,
// which is Eq. (57) exactly for translations (at every point) and for the centre's path, and
// divergence-free, so that the grid fluxes of every dual cell sum to zero (the geometric
// conservation law on a moving grid: a uniform flow stays uniform).
#include <Eigen/Core>

#include "shared/rigid_transform.hpp"

namespace towtank {

struct GridVelocity {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // where the block's centre is now
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // of the centre
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();     // angular velocity

  bool moving() const { return !velocity.isZero(0) || !omega.isZero(0); }
  Eigen::Vector3d at(const Eigen::Vector3d& x) const { return velocity + omega.cross(x - centre); }
  // The velocity gradient d(v_g)_i / dx_j (skew).
  Eigen::Matrix3d gradient() const;
};

// Eq. (57) for a block whose centre is `centre` in its reference position, placed by `now`,
// `before` and (BDF2, when not null) `before_that` at successive time levels dt apart.
GridVelocity grid_velocity(const Eigen::Vector3d& centre, const RigidTransform& now, const RigidTransform& before, const RigidTransform* before_that,
                           double dt);

}  // namespace towtank
