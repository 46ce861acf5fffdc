// Hough-Ordway propeller body force (Eqs. 28-33): the disk's integrals give back the prescribed
// thrust and torque (exact quadrature to 1e-10, a grid of the disk to 0.5 %), the force vanishes
// at hub and tip, and the disk moves with its object.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "shared/config_schema.hpp"
#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "shared/grid_generators/grid_generators.hpp"
#include "solver/propeller/hough_ordway.hpp"

using namespace towtank;
using namespace towtank::propeller;
using Eigen::Vector3d;

namespace {
constexpr double pi = std::numbers::pi;

PropellerDisk sample_disk() {
  PropellerDisk d;
  d.centre = {0.98, 0.01, -0.04};
  d.axis = Vector3d(1.0, 0.05, -0.1).normalized();
  d.radius = 0.03;
  d.hub_ratio = 0.25;
  d.thickness = 0.006;
  return d;
}

// Two unit vectors completing the disk axis to a right-handed frame.
std::pair<Vector3d, Vector3d> frame(const Vector3d& a) {
  const Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  return {e1, e2};
}

struct Totals {
  double thrust, torque, sideways;
};

// P_n(x) and P_n'(x) by the three-term recurrence.
std::pair<double, double> legendre(int n, double x) {
  double p0 = 1, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return {p1, n * (x * p1 - p0) / (x * x - 1)};
}

// Gauss-Legendre nodes and weights on [0, 1].
std::vector<std::pair<double, double>> gauss(int n) {
  std::vector<std::pair<double, double>> g;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {  // Newton on P_n
      const auto [p, dp] = legendre(n, x);
      x -= p / dp;
      if (std::abs(p / dp) < 1e-16) break;
    }
    const double dp = legendre(n, x).second;
    g.push_back({0.5 * (x + 1), 1.0 / ((1 - x * x) * dp * dp)});
  }
  return g;
}
}  // namespace

TEST_CASE("exact quadrature of the force density recovers thrust and torque to 1e-10", "[propeller]") {
  const PropellerDisk d = sample_disk();
  const PropellerLoad load{2.0e-3, 5.0e-5};
  const RigidTransform placement = body_placement({-0.1, 0.02, 0.01}, {0.05, -0.03, 0.2}, {0.5, 0, 0});
  const HoughOrdwayForce prop(d, load);
  const Vector3d axis = placement.apply_to_vector(d.axis), centre = placement.apply(d.centre);
  const auto [e1, e2] = frame(axis);
  // r* = 1 - u^2 turns the integrands into polynomials in u: Gauss-Legendre in u is exact.
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  const double rh = d.hub_ratio, rp = d.radius;
  const int n_theta = 16;
  for (const auto& [ua, wa] : gauss(3))
    for (const auto& [u, wu] : gauss(8))
      for (int t = 0; t < n_theta; ++t) {
        const double s = 1 - u * u, r = rp * (rh + (1 - rh) * s), dr_du = 2 * u * rp * (1 - rh);
        const double theta = 2 * pi * (t + 0.5) / n_theta, along = (ua - 0.5) * d.thickness;
        const Vector3d x = centre + along * axis + r * (std::cos(theta) * e1 + std::sin(theta) * e2);
        const double dv = wa * d.thickness * wu * dr_du * (2 * pi / n_theta) * r;
        const Vector3d f = prop.density(x, placement);
        force += f * dv;
        moment += (x - centre).cross(f) * dv;
      }
  CHECK(force.dot(axis) == Approx(load.thrust).epsilon(1e-10));
  CHECK(moment.dot(axis) == Approx(load.torque).epsilon(1e-10));
  CHECK((force - force.dot(axis) * axis).norm() < 1e-12 * load.thrust);
}

TEST_CASE("a curvilinear grid of the disk integrates thrust and torque within 0.5 %", "[propeller]") {
  PropellerDisk d = sample_disk();
  d.axis = Vector3d::UnitZ();  // the O-grid's axis; the disk is then placed by its object
  d.centre = Vector3d::Zero();
  const PropellerLoad load{1.0e-3, 2.0e-5};
  const HoughOrdwayForce prop(d, load);
  const std::string yaml = "kind: cylinder_ogrid\nradius: " + std::to_string(d.radius * d.hub_ratio) +
                           "\nouter_radius: " + std::to_string(d.radius) + "\nni: 81\nnj: 97\nnk: 5\nspan: " +
                           std::to_string(d.thickness) + "\nwall_spacing: 0\ncentre: [0, 0, " + std::to_string(-0.5 * d.thickness) + "]\n";
  const StructuredBlock grid = generate_grid(config::check(yaml, "disk.yaml", generate_section_spec(), "."), "disk").at(0);
  const RigidTransform placement = body_placement({0.3, 0.0, -0.02}, {0.0, 0.1, 0.4}, {0, 0, 0});
  StructuredBlock moved = grid;
  for (std::size_t n = 0; n < grid.point_count(); ++n) {
    const Vector3d p = placement.apply(grid.point(n));
    moved.x()[n] = p.x(), moved.y()[n] = p.y(), moved.z()[n] = p.z();
  }
  const std::vector<Vector3d> f = prop.density(moved, placement);
  // Node volumes: each cell's volume shared equally by its eight corners (the trapezoidal rule).
  std::vector<double> volume(grid.point_count(), 0.0);
  for (int k = 0; k + 1 < grid.nk(); ++k)
    for (int j = 0; j + 1 < grid.nj(); ++j)
      for (int i = 0; i + 1 < grid.ni(); ++i) {
        const double dr = (grid.point(i + 1, j, k) - grid.point(i, j, k)).norm(), r_mid = (grid.point(i, j, k).head<2>().norm() + grid.point(i + 1, j, k).head<2>().norm()) / 2;
        const double dtheta = 2 * pi / (grid.nj() - 1), dz = grid.z()[grid.index(i, j, k + 1)] - grid.z()[grid.index(i, j, k)];
        const double v = dr * r_mid * dtheta * dz;  // the exact volume of the annular cell
        for (int c = 0; c < 8; ++c) volume[grid.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))] += v / 8;
      }
  const Vector3d axis = placement.apply_to_vector(d.axis), centre = placement.apply(d.centre);
  double thrust = 0, torque = 0;
  for (std::size_t n = 0; n < grid.point_count(); ++n) {
    if (grid.ijk(n).j == grid.nj() - 1) continue;  // the seam's points are the j = 0 points again
    thrust += f[n].dot(axis) * volume[n] * (grid.ijk(n).j == 0 ? 2.0 : 1.0);
    torque += (moved.point(n) - centre).cross(f[n]).dot(axis) * volume[n] * (grid.ijk(n).j == 0 ? 2.0 : 1.0);
  }
  SUCCEED("grid/prescribed: thrust " << thrust / load.thrust << ", torque " << torque / load.torque);
  CHECK(thrust == Approx(load.thrust).epsilon(5e-3));
  CHECK(torque == Approx(load.torque).epsilon(5e-3));
}

TEST_CASE("the force vanishes at hub and tip and outside the disk", "[propeller]") {
  const PropellerDisk d = sample_disk();
  const HoughOrdwayForce prop(d, {1e-3, 1e-5});
  const auto [e1, e2] = frame(d.axis);
  auto at = [&](double r, double along) { return prop.density(d.centre + along * d.axis + r * e1).norm(); };
  const double hub = d.hub_ratio * d.radius;
  CHECK(at(hub, 0.0) == 0.0);
  CHECK(at(d.radius, 0.0) == 0.0);
  CHECK(at(hub + 1e-9, 0.0) < 1e-6 * at(0.6 * d.radius, 0.0));
  CHECK(at(d.radius - 1e-9, 0.0) < 1e-3 * at(0.6 * d.radius, 0.0));  // ~ sqrt(1 - r*)
  CHECK(at(0.6 * d.radius, 0.51 * d.thickness) == 0.0);
  CHECK(at(0.5 * hub, 0.0) == 0.0);
  CHECK(at(1.01 * d.radius, 0.0) == 0.0);
}

TEST_CASE("the disk moves and rotates with its object", "[propeller]") {
  const PropellerDisk d = sample_disk();
  const HoughOrdwayForce prop(d, {1e-3, 3e-5});
  const RigidTransform placement = body_placement({0.2, -0.1, 0.03}, {0.1, 0.05, -0.3}, {0.5, 0, 0});
  const auto [e1, e2] = frame(d.axis);
  for (double r : {0.4, 0.7, 0.95}) {
    const Vector3d x_ship = d.centre + 0.001 * d.axis + r * d.radius * (0.6 * e1 + 0.8 * e2);
    const Vector3d moved = prop.density(placement.apply(x_ship), placement);
    CHECK((moved - placement.apply_to_vector(prop.density(x_ship))).norm() < 1e-12 * moved.norm());
    CHECK(moved.norm() > 0);
  }
}

TEST_CASE("coefficients match the paper's (30)-(31): K_T, K_Q, J and the reaction on the ship", "[propeller]") {
  const PropellerDisk d = sample_disk();
  const PropellerLoad load = PropellerLoad::from_coefficients(0.2, 0.03, 0.8, d.radius);
  const double dd = 2 * d.radius, n = 1 / (0.8 * dd);
  CHECK(load.thrust == Approx(0.2 * n * n * std::pow(dd, 4)));
  const HoughOrdwayForce prop(d, load);
  const double rh = d.hub_ratio, ct = load.thrust / (pi * d.radius * d.radius / 2);
  CHECK(prop.axial_coefficient() == Approx(ct / d.thickness * 105 / (16 * (4 + 3 * rh) * (1 - rh))));
  CHECK(prop.tangential_coefficient() == Approx(0.03 / (d.thickness * 0.8 * 0.8) * 105 / (pi * (4 + 3 * rh) * (1 - rh))));
  const motions::BodyLoads r = prop.reaction_on_body({0.5, 0, 0});
  CHECK((r.force_ship + load.thrust * d.axis).norm() < 1e-15);
  CHECK(r.moment_ship.dot(d.axis) == Approx(-load.torque));
  CHECK_THROWS_AS(HoughOrdwayForce({.radius = -1}, load), InputError);
  PropellerDisk bad = d;
  bad.hub_ratio = 1.0;
  CHECK_THROWS_WITH(HoughOrdwayForce(bad, load), Catch::Contains("hub ratio"));
}
