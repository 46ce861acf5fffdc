// The 2D solver on several point-matched blocks and on an O-grid seam: the joined dual mesh is
// the one-block mesh (same volumes), closes and gives exact gradients of linear fields; flows with
// analytic answers across interfaces in turned orientation (Poiseuille, uniform streams), slip and
// far-field conditions, and Taylor-Couette flow through an O-grid seam at second order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "shared/error.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/flow/wall_forces.hpp"
#include "solver/mesh/dual_mesh.hpp"

using namespace towtank;

namespace {

using Map = Eigen::Vector2d (*)(double, double);

Eigen::Vector2d skew(double s, double t) {  // the unit square, skewed and stretched
  return {s + 0.08 * std::sin(M_PI * s) * std::sin(M_PI * t) + 0.1 * t, 0.6 * t * t + 0.4 * t + 0.05 * std::sin(2 * M_PI * s)};
}
Eigen::Vector2d channel(double s, double t) { return {4 * s, t}; }  // [0, 4] x [0, 1]

StructuredBlock block_of(const std::string& name, int ni, int nj, const std::function<Eigen::Vector2d(int, int)>& at) {
  StructuredBlock b(name, ni, nj, 1);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const Eigen::Vector2d p = at(i, j);
      b.set_point(i, j, 0, {p.x(), p.y(), 0});
    }
  return b;
}

// The image of the unit square with n x m points, whole.
StructuredBlock whole(Map f, int n, int m) {
  return block_of("whole", n, m, [&](int i, int j) { return f(double(i) / (n - 1), double(j) / (m - 1)); });
}

// The same points in two blocks: s <= 1/2 as it is, s >= 1/2 turned by 90 degrees (its i runs
// along +t, its j along -s), so that the interface joins the left block's imax to the right
// block's jmax.
std::vector<StructuredBlock> halves(Map f, int n, int m) {
  const int h = (n - 1) / 2;
  StructuredBlock left = block_of("left", h + 1, m, [&](int i, int j) { return f(double(i) / (n - 1), double(j) / (m - 1)); });
  StructuredBlock right = block_of("right", m, n - h, [&](int i, int j) { return f(double(n - 1 - j) / (n - 1), double(i) / (m - 1)); });
  return {left, right};
}

std::map<std::pair<long, long>, double> volumes_by_point(const DualMesh2d& mesh) {
  std::map<std::pair<long, long>, double> v;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) v[{std::lround(mesh.point(n).x() * 1e9), std::lround(mesh.point(n).y() * 1e9)}] = mesh.volume(n);
  return v;
}

FlowOptions quiet(double re, double dt) {
  FlowOptions o;
  o.reynolds = re;
  o.time_step = dt;
  o.pressure_tolerance = 1e-12;
  o.momentum_tolerance = 1e-12;
  return o;
}

int steady(IncompressibleFlow2d& flow, double tolerance, int max_steps) {
  double last = 0;
  for (int s = 0; s < max_steps; ++s) {
    const StepReport r = flow.step();
    if (r.velocity_change < tolerance) return s;
    last = r.velocity_change;
  }
  WARN("not steady after " << max_steps << " steps: max |dv/dt| = " << last);
  return max_steps;
}

}  // namespace

TEST_CASE("two point-matched blocks in turned orientation make the one-block dual mesh", "[flow2d][multiblock]") {
  const DualMesh2d one(whole(skew, 17, 13)), two(halves(skew, 17, 13));
  REQUIRE(two.block_count() == 2);
  CHECK(two.nodes() == one.nodes());
  CHECK(two.shared_nodes() == 13);
  CHECK(two.faces().size() == one.faces().size());
  const auto a = volumes_by_point(one), b = volumes_by_point(two);
  REQUIRE(a.size() == b.size());
  for (const auto& [p, v] : a) CHECK(b.at(p) == Approx(v).epsilon(1e-13));
  // Every dual cell closes; the interface patches (left.imax, right.jmax) have no boundary faces.
  std::vector<Eigen::Vector2d> sum(two.nodes(), Eigen::Vector2d::Zero());
  for (const DualFace& f : two.faces()) sum[f.a] += f.area, sum[f.b] -= f.area;
  for (const BoundaryFace& e : two.boundary_faces()) {
    sum[e.node] += e.area;
    CHECK(e.patch != DualMesh2d::patch(0, Side::IMax));
    CHECK(e.patch != DualMesh2d::patch(1, Side::JMax));
  }
  for (const Eigen::Vector2d& s : sum) CHECK(s.norm() < 1e-15);
  // Gradients of a linear field are exact everywhere, least squares on the interface included.
  std::vector<double> phi(two.nodes());
  for (std::size_t n = 0; n < two.nodes(); ++n) phi[n] = 0.3 + 1.7 * two.point(n).x() - 0.9 * two.point(n).y();
  for (const Eigen::Vector2d& g : two.gradient(phi)) CHECK((g - Eigen::Vector2d(1.7, -0.9)).norm() < 1e-11);
}

TEST_CASE("an O-grid's seam is interior: the annulus closes, only the walls are boundary", "[flow2d][multiblock]") {
  const int ni = 9, nj = 33;
  const StructuredBlock ring = block_of("ring", ni, nj, [&](int i, int j) {
    const double r = 0.5 + 0.5 * i / (ni - 1.0), th = j == nj - 1 ? 0.0 : 2 * M_PI * j / (nj - 1);
    return Eigen::Vector2d(r * std::cos(th), r * std::sin(th));
  });
  const DualMesh2d mesh(ring);
  CHECK(mesh.nodes() == static_cast<std::size_t>(ni * (nj - 1)));
  CHECK(mesh.shared_nodes() == static_cast<std::size_t>(ni));
  double volume = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) volume += mesh.volume(n);
  const double polygon = 0.5 * (nj - 1) * std::sin(2 * M_PI / (nj - 1)) * (1.0 - 0.25);  // inscribed polygons
  CHECK(volume == Approx(polygon).epsilon(1e-13));
  for (const BoundaryFace& e : mesh.boundary_faces()) CHECK((e.patch == int(Side::IMin) || e.patch == int(Side::IMax)));
}

TEST_CASE("blocks that overlap, or a collapsed edge, are refused with where", "[flow2d][multiblock][errors]") {
  std::vector<StructuredBlock> blocks = {whole(skew, 5, 5), whole(skew, 5, 5)};
  blocks[1] = block_of("copy", 5, 5, [](int i, int j) { return skew(i / 4.0, j / 4.0); });
  CHECK_THROWS_WITH(DualMesh2d(blocks), Catch::Contains("blocks overlap") && Catch::Contains("overlapping grids are overset"));
  const StructuredBlock collapsed = block_of("pinched", 4, 4, [](int i, int j) { return Eigen::Vector2d(i == 1 && j == 0 ? 0.0 : i, j); });
  CHECK_THROWS_WITH(DualMesh2d(collapsed), Catch::Contains("block 'pinched'"));
}

TEST_CASE("a uniform stream through two skewed blocks joined in turned orientation stays uniform", "[flow2d][multiblock]") {
  const DualMesh2d mesh(halves(skew, 21, 15));
  const Eigen::Vector2d stream(1.0, 0.25);
  std::vector<BoundaryCondition2d> bc(8, BoundaryCondition2d::inlet(stream));
  bc[DualMesh2d::patch(1, Side::JMin)] = BoundaryCondition2d::outlet();  // the right block's jmin is s = 1
  IncompressibleFlow2d flow(mesh, bc, quiet(50, 0.02));
  for (std::size_t n = 0; n < mesh.nodes(); ++n) flow.u()[n] = stream.x(), flow.v()[n] = stream.y();
  for (int s = 0; s < 20; ++s) flow.step();
  double err = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) err = std::max(err, std::hypot(flow.u()[n] - stream.x(), flow.v()[n] - stream.y()));
  CHECK(err < 1e-9);
}

TEST_CASE("far field on every side keeps a uniform stream uniform", "[flow2d][multiblock]") {
  const DualMesh2d mesh(whole(skew, 17, 17));
  const Eigen::Vector2d stream(0.8, -0.3);
  IncompressibleFlow2d flow(mesh, std::vector<BoundaryCondition2d>(4, BoundaryCondition2d::far_field(stream)), quiet(20, 0.05));
  for (std::size_t n = 0; n < mesh.nodes(); ++n) flow.u()[n] = stream.x(), flow.v()[n] = stream.y();
  for (int s = 0; s < 20; ++s) flow.step();
  double err = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) err = std::max(err, std::hypot(flow.u()[n] - stream.x(), flow.v()[n] - stream.y()));
  CHECK(err < 1e-9);
}

namespace {
// Plane Poiseuille flow in [0, 4] x [0, 1], mean velocity 1: u = 6 y (1 - y), dp/dx = -12 / Re.
double poiseuille(double y) { return 6 * y * (1 - y); }

// Steady flow from a parabolic inlet to an outlet; returns max |u - exact| and checks v and dp/dx.
// With the quadratic face fluxes (the default) or without: both are exact for it (the outlet's
// boundary faces take their quadratic part too).
double poiseuille_error(const DualMesh2d& mesh, std::vector<BoundaryCondition2d> bc, double re, bool quadratic) {
  FlowOptions o = quiet(re, 0.1);
  o.quadratic_face_fluxes = quadratic;
  IncompressibleFlow2d flow(mesh, std::move(bc), o);
  CHECK(steady(flow, 1e-9, 3000) < 3000);
  double err = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) {
    err = std::max(err, std::abs(flow.u()[n] - poiseuille(mesh.point(n).y())));
    CHECK(std::abs(flow.v()[n]) < 1e-6);
  }
  const auto grad_p = mesh.gradient(flow.p());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) CHECK(grad_p[n].x() == Approx(-12 / re).epsilon(1e-4));
  return err;
}
}  // namespace

TEST_CASE("Poiseuille flow across an interface of turned blocks is exact", "[flow2d][multiblock]") {
  const DualMesh2d mesh(halves(channel, 33, 9));
  const auto inlet = BoundaryCondition2d::inlet([](const Eigen::Vector2d& x) { return Eigen::Vector2d(poiseuille(x.y()), 0); });
  std::vector<BoundaryCondition2d> bc(8, BoundaryCondition2d::wall());
  bc[DualMesh2d::patch(0, Side::IMin)] = inlet;
  bc[DualMesh2d::patch(1, Side::JMin)] = BoundaryCondition2d::outlet();
  CHECK(poiseuille_error(mesh, bc, 10, GENERATE(false, true)) < 1e-6);
}

TEST_CASE("a slip plane on the centreline gives the same half channel", "[flow2d][multiblock]") {
  const DualMesh2d mesh(block_of("half", 33, 9, [](int i, int j) { return Eigen::Vector2d(4.0 * i / 32, 0.5 * j / 8); }));
  std::vector<BoundaryCondition2d> bc(4, BoundaryCondition2d::wall());
  bc[int(Side::IMin)] = BoundaryCondition2d::inlet([](const Eigen::Vector2d& x) { return Eigen::Vector2d(poiseuille(x.y()), 0); });
  bc[int(Side::IMax)] = BoundaryCondition2d::outlet();
  bc[int(Side::JMax)] = BoundaryCondition2d::slip();
  CHECK(poiseuille_error(mesh, bc, 10, GENERATE(false, true)) < 1e-6);
}

namespace {
// Taylor-Couette flow between r = 1/2 (turning at speed 1) and r = 1 (at rest):
// u_theta = a r + b / r with a = -2/3, b = 2/3 (u(1/2) = 1, u(1) = 0).
struct CouetteErrors {
  double velocity, torque;  // max velocity error; relative error of the inner wall's viscous torque
};
// `stretch` > 0 clusters the radial points at the outer wall: r = 1/2 + (1/2) tanh(stretch s) / tanh(stretch).
CouetteErrors couette_errors(int ni, int nj, double stretch = 0, double local_number = 0) {
  const StructuredBlock ring = block_of("ring", ni, nj, [&](int i, int j) {
    const double s = i / (ni - 1.0), f = stretch > 0 ? std::tanh(stretch * s) / std::tanh(stretch) : s;
    const double r = 0.5 + 0.5 * f, th = j == nj - 1 ? 0.0 : 2 * M_PI * j / (nj - 1);
    return Eigen::Vector2d(r * std::cos(th), r * std::sin(th));
  });
  const DualMesh2d mesh(ring);
  const double a = -2.0 / 3.0, b = 2.0 / 3.0;
  auto exact = [&](const Eigen::Vector2d& x) -> Eigen::Vector2d {
    const double r = x.norm();
    return Eigen::Vector2d(-x.y() / r, x.x() / r) * (a * r + b / r);
  };
  std::vector<BoundaryCondition2d> bc(4, BoundaryCondition2d::wall());
  bc[int(Side::IMin)] = BoundaryCondition2d::inlet(exact);  // the turning inner wall: tangential, no flux
  FlowOptions o = quiet(5, 0.05);
  o.local_viscous_number = local_number;
  IncompressibleFlow2d flow(mesh, bc, o);
  CHECK(steady(flow, 1e-8, 4000) < 4000);
  double err = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n)
    err = std::max(err, (Eigen::Vector2d(flow.u()[n], flow.v()[n]) - exact(mesh.point(n))).norm());
  // The fluid's torque on the inner wall: tau_r_theta = -2 nu b / r^2 at r = 1/2, over the
  // circumference: M = 2 pi r^2 tau (the wall drags the fluid forward, the fluid holds it back).
  const double nu = 1.0 / 5, torque = 2 * M_PI * 0.25 * (-2 * nu * b / 0.25);
  std::vector<bool> inner(4, false);
  inner[int(Side::IMin)] = true;
  const WallForce2d f = wall_force(mesh, flow.u(), flow.v(), flow.p(), 5, inner, Eigen::Vector2d::Zero());
  return {err, std::abs(f.moment_viscous / torque - 1)};
}
}  // namespace

TEST_CASE("Taylor-Couette flow through an O-grid seam converges at second order", "[flow2d][multiblock][seam]") {
  const CouetteErrors coarse = couette_errors(9, 33), fine = couette_errors(17, 65);
  INFO("max velocity error " << coarse.velocity << " -> " << fine.velocity << "; torque " << coarse.torque << " -> " << fine.torque);
  CHECK(fine.velocity < 5e-3);
  CHECK(std::log2(coarse.velocity / fine.velocity) > 1.8);
  CHECK(std::log2(coarse.torque / fine.torque) > 1.75);  // 1.82 measured
}

// Known defect 1 (docs/flow-solver.md), hidden: the points cluster at the outer wall (first cell
// 0.001, nu dt / h^2 ~ 9000) and on 33 x 129 the run does not settle (max |dv/dt| 0.11 after 4000
// steps) unless every step does 6 correctors.
TEST_CASE("Taylor-Couette on a radially stretched O-grid: velocity and wall torque", "[.][couette_stretched]") {
  const CouetteErrors a = couette_errors(9, 33, 2.5), b = couette_errors(17, 65, 2.5), c = couette_errors(33, 129, 2.5);
  WARN("velocity " << a.velocity << " " << b.velocity << " " << c.velocity << "; torque " << a.torque << " " << b.torque << " " << c.torque);
  CHECK(std::log2(b.torque / c.torque) > 1.8);
}

// The same with local pseudo-time steps (FlowOptions::local_viscous_number = 4): the fine wall
// cells take small steps, the coarse ones 0.05. Measured 2026-12-21: steady after 46, 59, 198
// steps; velocity error 0.0041, 0.0012, 0.00027 (the 6-corrector result); torque error 0.077,
// 0.025, 0.0068 (order 1.85).
TEST_CASE("local pseudo-time steps settle Taylor-Couette on the stretched O-grid (known defect 1)", "[flow2d][multiblock][seam]") {
  const CouetteErrors b = couette_errors(17, 65, 2.5, 4), c = couette_errors(33, 129, 2.5, 4);
  INFO("velocity " << b.velocity << " " << c.velocity << "; torque " << b.torque << " " << c.torque);
  CHECK(c.velocity < 3e-4);
  CHECK(std::log2(b.velocity / c.velocity) > 1.9);
  CHECK(std::log2(b.torque / c.torque) > 1.8);
}

#include "shared/config_schema.hpp"
#include "shared/grid_generators/grid_generators.hpp"

TEST_CASE("the DFG channel's five blocks join into one mesh around a closed cylinder wall", "[flow2d][multiblock][dfg]") {
  const config::Section s =
      config::check("kind: dfg_channel\nquarter: 8\nradial: 7\nwall_spacing: 0.05\nwake: 13\n", "test.yaml", generate_section_spec(), ".");
  const std::vector<StructuredBlock> blocks = generate_grid(s, "dfg");
  REQUIRE(blocks.size() == 5);
  const DualMesh2d mesh(blocks);
  // Area: the channel minus the cylinder's inscribed polygon of 32 sides.
  double volume = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) volume += mesh.volume(n);
  const double polygon = 0.5 * 32 * std::sin(2 * M_PI / 32) * 0.25;
  CHECK(volume == Approx(22 * 4.1 - polygon).epsilon(1e-12));
  // The O-grid's outer side and seam are joined everywhere; its wall closes (sum of S = 0).
  Eigen::Vector2d wall = Eigen::Vector2d::Zero();
  int outer = 0;
  for (const BoundaryFace& e : mesh.boundary_faces()) {
    if (e.patch == DualMesh2d::patch(0, Side::IMin)) wall += e.area;
    if (e.patch == DualMesh2d::patch(0, Side::IMax) || e.patch == DualMesh2d::patch(0, Side::JMin)) ++outer;
  }
  CHECK(outer == 0);
  CHECK(wall.norm() < 1e-14);
  std::vector<double> phi(mesh.nodes());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) phi[n] = 2 * mesh.point(n).x() - mesh.point(n).y();
  for (const Eigen::Vector2d& g : mesh.gradient(phi)) CHECK((g - Eigen::Vector2d(2, -1)).norm() < 1e-10);
}
