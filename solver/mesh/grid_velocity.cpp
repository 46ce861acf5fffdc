#include "solver/mesh/grid_velocity.hpp"

namespace towtank {

Eigen::Matrix3d GridVelocity::gradient() const {
  Eigen::Matrix3d w;
  w << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
  return w;
}

GridVelocity grid_velocity(const Eigen::Vector3d& centre, const RigidTransform& now, const RigidTransform& before, const RigidTransform* before_that,
                           double dt) {
  // As differences, 1.5 (x^(n+1) - x^n) - 0.5 (x^n - x^(n-1)): exactly zero for a grid that stays.
  const double c1 = before_that ? 1.5 : 1.0, c2 = before_that ? -0.5 : 0.0;
  Eigen::Matrix3d a = c1 * (now.rotation - before.rotation) * now.rotation.transpose();
  Eigen::Vector3d v = c1 * (now.apply(centre) - before.apply(centre));
  if (before_that) a += c2 * (before.rotation - before_that->rotation) * now.rotation.transpose(), v += c2 * (before.apply(centre) - before_that->apply(centre));
  const Eigen::Matrix3d w = 0.5 * (a - a.transpose()) / dt;
  GridVelocity g;
  g.centre = now.apply(centre);
  g.velocity = v / dt;
  g.omega = {w(2, 1), w(0, 2), w(1, 0)};
  return g;
}

}  // namespace towtank
