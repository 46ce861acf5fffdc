// Euler angles, J1 and J2 (Eqs. 36-37) against elementary rotations and finite differences of
// rotation matrices; rigid transforms' algebra.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "shared/euler_angles.hpp"

using namespace towtank;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// A smooth motion through general attitudes.
EulerAngles attitude(double t) { return {0.3 * std::sin(1.3 * t) + 0.1, 0.4 * std::cos(0.7 * t) - 0.2, 1.1 * t + 0.5}; }
Vector3d attitude_rate(double t) { return {0.3 * 1.3 * std::cos(1.3 * t), -0.4 * 0.7 * std::sin(0.7 * t), 1.1}; }

Vector3d vee(const Matrix3d& w) { return {w(2, 1), w(0, 2), w(1, 0)}; }

double max_abs(const Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("J1 is the z-y-x product of elementary rotations, orthonormal with J1^-1 = J1^T", "[transforms]") {
  for (double t : {0.0, 0.7, 2.1, -1.4}) {
    const EulerAngles a = attitude(t);
    const Matrix3d r = (AngleAxisd(a.yaw, Vector3d::UnitZ()) * AngleAxisd(a.pitch, Vector3d::UnitY()) *
                        AngleAxisd(a.roll, Vector3d::UnitX())).toRotationMatrix();
    CHECK(max_abs(j1(a) - r) < 1e-15);
    CHECK(max_abs(j1(a) * j1(a).transpose() - Matrix3d::Identity()) < 1e-15);
    CHECK(j1(a).determinant() == Approx(1.0).epsilon(1e-15));
    CHECK(max_abs(j1_inverse(a) - j1(a).transpose()) < 1e-16);
    CHECK(max_abs(j2(a) * j2_inverse(a) - Matrix3d::Identity()) < 1e-14);
  }
}

TEST_CASE("J2^-1 maps Euler-angle rates to the body angular velocity of the rotation (Eq. 36)", "[transforms]") {
  const double h = 1e-5;
  for (double t : {0.0, 0.9, 3.3}) {
    // Body-frame angular velocity from the rotation matrix itself: skew(nu2) = R^T dR/dt.
    const Matrix3d r = j1(attitude(t));
    const Matrix3d dr = (j1(attitude(t + h)) - j1(attitude(t - h))) / (2 * h);
    const Vector3d nu2_fd = vee(r.transpose() * dr);
    const Vector3d nu2 = j2_inverse(attitude(t)) * attitude_rate(t);
    CHECK((nu2 - nu2_fd).norm() < 1e-9);
    // and back: d(eta2)/dt = J2 nu2
    CHECK((j2(attitude(t)) * nu2_fd - attitude_rate(t)).norm() < 1e-9);
  }
}

TEST_CASE("J1 maps ship-frame velocity to earth-frame velocity of a body point (Eq. 37)", "[transforms]") {
  const double h = 1e-5;
  const Vector3d x_rot(0.5, 0.0, -0.1), x_s(0.9, 0.2, 0.05);
  auto eta1 = [](double t) { return Vector3d(0.2 * t, 0.05 * std::sin(t), 0.01 * t * t); };
  const double t = 1.2;
  // Velocity of the centre of rotation: d(eta1)/dt = J1 nu1  =>  nu1 = J1^T d(eta1)/dt.
  const Vector3d deta1 = (eta1(t + h) - eta1(t - h)) / (2 * h);
  const Vector3d nu1 = j1_inverse(attitude(t)) * deta1;
  // A body point moves with nu1 + nu2 x (x_s - x_rot) in the ship frame.
  auto place = [&](double tt) { return body_placement(eta1(tt), attitude(tt), x_rot).apply(x_s); };
  const Vector3d v_fd = (place(t + h) - place(t - h)) / (2 * h);
  const Vector3d nu2 = j2_inverse(attitude(t)) * attitude_rate(t);
  const Vector3d v = j1(attitude(t)) * (nu1 + nu2.cross(x_s - x_rot));
  CHECK((v - v_fd).norm() < 1e-8);
  // The centre of rotation itself only translates.
  CHECK((body_placement(eta1(t), attitude(t), x_rot).apply(x_rot) - (x_rot + eta1(t))).norm() < 1e-15);
}

TEST_CASE("Euler angles are recovered from their rotation and J2 refuses gimbal lock", "[transforms]") {
  for (double t : {0.0, 0.4, 1.9, -2.2}) {
    const EulerAngles a = attitude(t);
    const EulerAngles b = euler_angles_of(j1(a));
    CHECK(max_abs(j1(b) - j1(a)) < 1e-14);
    CHECK(b.pitch == Approx(a.pitch).margin(1e-14));
  }
  CHECK_THROWS_AS(j2({0.1, std::numbers::pi / 2, 0.0}), std::domain_error);
  const EulerAngles locked{0.0, std::numbers::pi / 2, 0.3};
  CHECK(max_abs(j1(euler_angles_of(j1(locked))) - j1(locked)) < 1e-12);
}

TEST_CASE("rigid transforms compose like functions and invert", "[transforms]") {
  const RigidTransform a = body_placement({1, 2, 3}, attitude(0.3), {0.5, 0, 0});
  const RigidTransform b = body_placement({-0.4, 0.1, 0}, attitude(1.7), {0, 0.2, 0});
  const Vector3d x(0.3, -0.7, 1.1);
  CHECK(((a * b).apply(x) - a.apply(b.apply(x))).norm() < 1e-14);
  CHECK(((a * a.inverse()).is_approx(RigidTransform::identity(), 1e-14)));
  CHECK((a.inverse().apply(a.apply(x)) - x).norm() < 1e-14);
  const RigidTransform about = RigidTransform::rotation_about(j1(attitude(0.9)), {1, 1, 0});
  CHECK((about.apply({1, 1, 0}) - Vector3d(1, 1, 0)).norm() < 1e-15);
}
