// The 2D incompressible solver: the dual mesh's geometric conservation, exact gradients of linear
// fields, free-stream preservation, and the lid-driven cavity against Ghia, Ghia & Shin (1982).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <tuple>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>
#include <limits>
#include <sstream>

#include "grids_2d.hpp"
#include "shared/config_schema.hpp"
#include "shared/grid_generators/grid_generators.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/flow/wall_forces.hpp"
#include "solver/mesh/dual_mesh.hpp"

using namespace towtank;
using test::skewed_block;
using test::square;

TEST_CASE("every dual cell closes and the volumes fill the block", "[flow2d]") {
  const DualMesh2d mesh(skewed_block(17, 13));
  std::vector<Eigen::Vector2d> sum(mesh.nodes(), Eigen::Vector2d::Zero());
  for (const DualFace& f : mesh.faces()) {
    sum[f.a] += f.area;
    sum[f.b] -= f.area;
  }
  double volume = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) {
    for (Side s : {Side::IMin, Side::IMax, Side::JMin, Side::JMax}) sum[n] += mesh.boundary_area(s, n);
    CHECK(sum[n].norm() < 1e-15);
    volume += mesh.volume(n);
  }
  // The block's area by the shoelace formula over its boundary.
  double area = 0;
  std::vector<Eigen::Vector2d> ring;
  for (int i = 0; i < mesh.ni(); ++i) ring.push_back(mesh.point(mesh.node(i, 0)));
  for (int j = 1; j < mesh.nj(); ++j) ring.push_back(mesh.point(mesh.node(mesh.ni() - 1, j)));
  for (int i = mesh.ni() - 2; i >= 0; --i) ring.push_back(mesh.point(mesh.node(i, mesh.nj() - 1)));
  for (int j = mesh.nj() - 2; j > 0; --j) ring.push_back(mesh.point(mesh.node(0, j)));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto& a = ring[k];
    const auto& b = ring[(k + 1) % ring.size()];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  CHECK(volume == Approx(area).epsilon(1e-13));
}

TEST_CASE("node gradients are exact for linear fields on a skewed grid", "[flow2d]") {
  const DualMesh2d mesh(skewed_block(15, 11));
  std::vector<double> phi(mesh.nodes());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) phi[n] = 1.5 - 2.0 * mesh.point(n).x() + 0.7 * mesh.point(n).y();
  for (const Eigen::Vector2d& g : mesh.gradient(phi)) CHECK((g - Eigen::Vector2d(-2.0, 0.7)).norm() < 1e-12);
}

TEST_CASE("a uniform stream through a skewed grid stays uniform", "[flow2d]") {
  const DualMesh2d mesh(skewed_block(21, 17));
  const Eigen::Vector2d stream(1.0, 0.25);
  std::vector<BoundaryCondition2d> sides(4);
  sides[0] = BoundaryCondition2d::inlet(stream);
  sides[1] = BoundaryCondition2d::outlet();
  sides[2] = BoundaryCondition2d::inlet(stream);
  sides[3] = BoundaryCondition2d::inlet(stream);
  FlowOptions o;
  o.reynolds = 50;
  o.time_step = 0.02;
  o.pressure_tolerance = 1e-12;
  o.momentum_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, sides, o);
  for (std::size_t n = 0; n < mesh.nodes(); ++n) flow.u()[n] = stream.x(), flow.v()[n] = stream.y();
  for (int s = 0; s < 20; ++s) {
    const auto r = flow.step();
    INFO("step " << s << " change " << r.velocity_change << " div " << r.divergence);
    CHECK(r.velocity_change < 1e-6);
  }
  double err = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) err = std::max(err, std::hypot(flow.u()[n] - stream.x(), flow.v()[n] - stream.y()));
  CHECK(err < 1e-9);
}

namespace {

struct Profile {
  std::vector<double> y, u, x, v;
};

Profile ghia(const std::string& file) {
  std::ifstream in(file);
  REQUIRE(in);
  Profile p;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'j') continue;
    std::stringstream s(line);
    std::string cell;
    std::vector<double> c;
    while (std::getline(s, cell, ',')) c.push_back(std::stod(cell));
    p.y.push_back(c[1]), p.u.push_back(c[2]), p.x.push_back(c[4]), p.v.push_back(c[5]);
  }
  return p;
}

// Linear interpolation of a nodal line profile.
double along(const std::vector<double>& s, const std::vector<double>& f, double at) {
  for (std::size_t k = 0; k + 1 < s.size(); ++k)
    if (at <= s[k + 1]) return f[k] + (f[k + 1] - f[k]) * (at - s[k]) / (s[k + 1] - s[k]);
  return f.back();
}

// Runs the cavity to steady state and returns the largest deviation from Ghia's centrelines.
double cavity_deviation(int n, double re, const std::string& reference, double dt) {
  const DualMesh2d mesh(square(n));
  std::vector<BoundaryCondition2d> sides(4);
  sides[3] = BoundaryCondition2d::wall({1.0, 0.0});
  FlowOptions o;
  o.reynolds = re;
  o.time_step = dt;
  IncompressibleFlow2d flow(mesh, sides, o);
  for (int s = 0; s < 20000; ++s)
    if (flow.step().velocity_change < 1e-6) break;
  const int mid = (n - 1) / 2;
  std::vector<double> ys, us, xs, vs;
  for (int j = 0; j < n; ++j) ys.push_back(mesh.point(mesh.node(mid, j)).y()), us.push_back(flow.u()[mesh.node(mid, j)]);
  for (int i = 0; i < n; ++i) xs.push_back(mesh.point(mesh.node(i, mid)).x()), vs.push_back(flow.v()[mesh.node(i, mid)]);
  const Profile g = ghia(reference);
  double worst = 0;
  for (std::size_t k = 0; k < g.y.size(); ++k) {
    worst = std::max(worst, std::abs(along(ys, us, g.y[k]) - g.u[k]));
    worst = std::max(worst, std::abs(along(xs, vs, g.x[k]) - g.v[k]));
  }
  return worst;
}

}  // namespace

TEST_CASE("lid-driven cavity at Re = 100 on 33 x 33 follows Ghia's centrelines", "[flow2d][cavity]") {
  const double worst = cavity_deviation(33, 100, std::string(TOWTANK_SOURCE_DIR) + "/tests/data/ghia_cavity_re100.csv", 0.05);
  SUCCEED("max deviation from Ghia (lid units): " << worst);
  CHECK(worst < 0.03);
}

TEST_CASE("a diverging run stops with the step, the variable and the grid point", "[flow2d][errors]") {
  const DualMesh2d mesh(square(9));
  std::vector<BoundaryCondition2d> sides(4);
  sides[3] = BoundaryCondition2d::wall({1.0, 0.0});
  IncompressibleFlow2d flow(mesh, sides, FlowOptions{});
  flow.step();
  flow.u()[mesh.node(3, 4)] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(flow.step(), DivergenceError);
  IncompressibleFlow2d again(mesh, sides, FlowOptions{});
  again.step();
  again.v()[mesh.node(5, 2)] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(again.step(), Catch::Contains("step 2") && Catch::Contains("v = inf") && Catch::Contains("(i, j) = (5, 2)") &&
                                      Catch::Contains("Reduce the time step"));
}

namespace {

// The lid-driven cavity's sides: three walls and the lid, the fourth side, moving at u = 1.
std::vector<BoundaryCondition2d> cavity_sides() {
  return {BoundaryCondition2d::wall(), BoundaryCondition2d::wall(), BoundaryCondition2d::wall(), BoundaryCondition2d::wall(Eigen::Vector2d(1, 0))};
}

// The flow's state as a checkpoint file, its group "flow".
void write_checkpoint(const IncompressibleFlow2d& flow, const std::filesystem::path& file) {
  CheckpointWriter w(file);
  flow.save(w, "flow");
  w.commit();
}

}  // namespace

TEST_CASE("a run restored from a checkpoint continues exactly as the uninterrupted run", "[flow2d][restart]") {
  // The lid-driven cavity on a skewed grid (the non-orthogonal sweeps act), with and without the
  // time-consistent smoothing (its parts of the last two steps' fluxes are in the checkpoint).
  const bool time_consistent = GENERATE(false, true);
  const DualMesh2d mesh(skewed_block(17, 17));
  const std::vector<BoundaryCondition2d> sides = cavity_sides();
  FlowOptions o;
  o.reynolds = 100;
  o.time_step = 0.05;
  o.time_consistent_smoothing = time_consistent;
  IncompressibleFlow2d full(mesh, sides, o);
  for (int n = 0; n < 10; ++n) full.step();
  const auto file = std::filesystem::temp_directory_path() / ("flow_restart_" + std::to_string(::getpid()) + ".h5");
  write_checkpoint(full, file);
  for (int n = 0; n < 10; ++n) full.step();
  IncompressibleFlow2d restarted(mesh, sides, o);
  restarted.restore(CheckpointReader(file), "flow", file.string());
  std::filesystem::remove(file);
  CHECK(restarted.steps_done() == 10);
  for (int n = 0; n < 10; ++n) restarted.step();
  double worst = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k)
    worst = std::max({worst, std::abs(restarted.u()[k] - full.u()[k]), std::abs(restarted.v()[k] - full.v()[k]),
                      std::abs(restarted.p()[k] - full.p()[k])});
  CHECK(worst <= 1e-12);
  CHECK(restarted.time() == full.time());
}

TEST_CASE("a checkpoint is refused by a run with the other Rhie-Chow smoothing", "[flow2d][restart]") {
  // A run continues exactly only with the smoothing that wrote its checkpoint: the message names
  // the file and the key to set.
  const bool written = GENERATE(false, true);
  const DualMesh2d mesh(skewed_block(9, 9));
  const std::vector<BoundaryCondition2d> sides = cavity_sides();
  FlowOptions o;
  o.time_step = 0.05;
  o.time_consistent_smoothing = written;
  IncompressibleFlow2d first(mesh, sides, o);
  for (int n = 0; n < 3; ++n) first.step();
  const auto file = std::filesystem::temp_directory_path() / ("flow_smoothing_" + std::to_string(::getpid()) + ".h5");
  write_checkpoint(first, file);
  o.time_consistent_smoothing = !written;
  IncompressibleFlow2d other(mesh, sides, o);
  const std::string key = std::string("time_consistent_smoothing: ") + (written ? "true" : "false");
  CHECK_THROWS_WITH(other.restore(CheckpointReader(file), "flow", file.string()),
                    Catch::Contains(file.string()) && Catch::Contains("written with solver." + key) && Catch::Contains("add `" + key + "`"));
  o.time_consistent_smoothing = written;
  IncompressibleFlow2d same(mesh, sides, o);
  CHECK_NOTHROW(same.restore(CheckpointReader(file), "flow", file.string()));
  std::filesystem::remove(file);
}

TEST_CASE("wall forces: pressure exact for linear fields, viscous for quadratic profiles (Eqs. 40-41)", "[flow2d][forces]") {
  // A sheared grid with straight sides: x = s + 0.3 t, y = 0.8 t, s, t in [0, 1] (area 0.8).
  StructuredBlock b("sheared", 13, 9, 1);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 13; ++i) {
      const double s = std::pow(i / 12.0, 1.3), t = j / 8.0;
      b.set_point(i, j, 0, {s + 0.3 * t, 0.8 * t, 0});
    }
  const DualMesh2d mesh(b);
  std::vector<double> zero(mesh.nodes(), 0.0), p(mesh.nodes()), u(mesh.nodes());
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    p[k] = 2 * mesh.point(k).x() + 3 * mesh.point(k).y() + 1;
    u[k] = mesh.point(k).y();  // Couette: u = y, v = 0
  }
  // Around the whole boundary: sum p S = integral of grad p = 0.8 (2, 3).
  const WallForce2d all = wall_force(mesh, zero, zero, p, 50, {true, true, true, true}, Eigen::Vector2d::Zero());
  CHECK(all.pressure.x() == Approx(1.6).epsilon(1e-12));
  CHECK(all.pressure.y() == Approx(2.4).epsilon(1e-12));
  CHECK(all.viscous.norm() == 0);
  // A uniform pressure on a closed boundary: no force, no moment.
  const std::vector<double> one(mesh.nodes(), 1.0);
  const WallForce2d uniform = wall_force(mesh, zero, zero, one, 50, {true, true, true, true}, Eigen::Vector2d(0.3, 0.2));
  CHECK(uniform.total().norm() < 1e-14);
  CHECK(std::abs(uniform.moment()) < 1e-14);
  // Couette flow drags the bottom wall (j = 0, length 1) forward with tau = (du/dy) / Re.
  const WallForce2d bottom = wall_force(mesh, u, zero, zero, 50, {false, false, true, false}, Eigen::Vector2d::Zero());
  CHECK(bottom.viscous.x() == Approx(1.0 / 50).epsilon(1e-12));
  CHECK(std::abs(bottom.viscous.y()) < 1e-14);
  // and the top wall (moving with the fluid above it) back with the same force.
  const WallForce2d top = wall_force(mesh, u, zero, zero, 50, {false, false, false, true}, Eigen::Vector2d::Zero());
  CHECK(top.viscous.x() == Approx(-1.0 / 50).epsilon(1e-12));
  // Poiseuille between the plates, u = y (0.8 - y): the wall shear 0.8 / Re on each wall is exact
  // too (three-point one-sided differences at the wall, second order; two points would give 0.7 / Re).
  std::vector<double> parabola(mesh.nodes());
  for (std::size_t k = 0; k < mesh.nodes(); ++k) parabola[k] = mesh.point(k).y() * (0.8 - mesh.point(k).y());
  const WallForce2d plates = wall_force(mesh, parabola, zero, zero, 50, {false, false, true, true}, Eigen::Vector2d::Zero());
  CHECK(plates.viscous.x() == Approx(2 * 0.8 / 50).epsilon(1e-12));
}

namespace {

// A time-dependent manufactured solution in the closed unit square (walls at rest; on another
// domain, such as the skewed grid's, the same source drives a flow that is not this one): the stream
// function psi = T(t) sin^2(pi x) sin^2(pi y), T = cos(pi t), whose velocity and its normal
// derivative vanish on the walls, and p = T(t) cos(pi x) cos(pi y). The source S of Eq. (1) makes
// it exact: S = T' v0 + T^2 (v0 . grad) v0 + T grad p0 - nu T lap v0.
struct Unsteady {
  double nu;
  static double T(double t) { return std::cos(M_PI * t); }
  static Eigen::Vector2d v0(const Eigen::Vector2d& x) {
    const double a = M_PI * x.x(), b = M_PI * x.y();
    return {M_PI * std::pow(std::sin(a), 2) * std::sin(2 * b), -M_PI * std::sin(2 * a) * std::pow(std::sin(b), 2)};
  }
  Eigen::Vector2d source(const Eigen::Vector2d& x, double t) const {
    const double a = M_PI * x.x(), b = M_PI * x.y(), pi = M_PI, pi2 = M_PI * M_PI;
    const double sa = std::sin(a), sb = std::sin(b), s2a = std::sin(2 * a), s2b = std::sin(2 * b), c2a = std::cos(2 * a), c2b = std::cos(2 * b);
    const Eigen::Vector2d v = v0(x);
    const double ux = pi2 * s2a * s2b, uy = 2 * pi2 * sa * sa * c2b, vx = -2 * pi2 * c2a * sb * sb, vy = -pi2 * s2a * s2b;
    const Eigen::Vector2d lap(pi * s2b * (2 * pi2 * c2a - 4 * pi2 * sa * sa), pi * s2a * (4 * pi2 * sb * sb - 2 * pi2 * c2b));
    const Eigen::Vector2d grad_p(-pi * sa * std::cos(b), -pi * std::cos(a) * sb);
    const Eigen::Vector2d convection(v.x() * ux + v.y() * uy, v.x() * vx + v.y() * vy);
    const double T0 = T(t), dT = -pi * std::sin(pi * t);
    return dT * v + T0 * T0 * convection + T0 * grad_p - nu * T0 * lap;
  }
};

// The manufactured flow's solver with time step dt, at the exact field of t = 0.
std::unique_ptr<IncompressibleFlow2d> unsteady_flow(const DualMesh2d& mesh, double dt, FlowOptions o) {
  const Unsteady m{1.0 / o.reynolds};
  o.time_step = dt;
  auto flow = std::make_unique<IncompressibleFlow2d>(mesh, std::vector<BoundaryCondition2d>(4), o);
  flow->set_source([m](const Eigen::Vector2d& x, double t) { return m.source(x, t); });
  for (std::size_t n = 0; n < mesh.nodes(); ++n) {
    const Eigen::Vector2d v = Unsteady::v0(mesh.point(n));
    flow->u()[n] = v.x(), flow->v()[n] = v.y();
  }
  return flow;
}

// Velocity at t_end from the exact field at t = 0, with time step dt.
std::vector<Eigen::Vector2d> unsteady_run(const DualMesh2d& mesh, double dt, double t_end, FlowOptions o) {
  const auto flow_at_start = unsteady_flow(mesh, dt, o);
  IncompressibleFlow2d& flow = *flow_at_start;
  const long steps = std::lround(t_end / dt);
  for (long s = 0; s < steps; ++s) flow.step();
  std::vector<Eigen::Vector2d> v;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) v.push_back({flow.u()[n], flow.v()[n]});
  return v;
}

double max_difference(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, (a[n] - b[n]).norm());
  return d;
}

}  // namespace

// On one grid the spatial error is the same for every step: the differences between the
// solutions at dt, dt/2, dt/4 and dt/8 (to t = 0.48, Re 10) are the temporal error alone, and
// shrink by 2^p. Returns the two finer ratios' orders and the finest difference.
struct TemporalOrders {
  double first, second, finest;
};
TemporalOrders temporal_orders(const DualMesh2d& mesh, int outer_iterations, bool time_consistent_smoothing = false) {
  FlowOptions o;
  o.reynolds = 10;
  o.outer_iterations = outer_iterations;
  o.time_consistent_smoothing = time_consistent_smoothing;
  const auto v1 = unsteady_run(mesh, 0.04, 0.48, o), v2 = unsteady_run(mesh, 0.02, 0.48, o), v3 = unsteady_run(mesh, 0.01, 0.48, o),
             v4 = unsteady_run(mesh, 0.005, 0.48, o);
  const double d12 = max_difference(v1, v2), d23 = max_difference(v2, v3), d34 = max_difference(v3, v4);
  UNSCOPED_INFO("temporal differences " << d12 << ", " << d23 << ", " << d34 << ": orders " << std::log2(d12 / d23) << ", "
                                        << std::log2(d23 / d34));
  return {std::log2(d12 / d23), std::log2(d23 / d34), d34};
}

TEST_CASE("BDF2 with PISO converges at second order in time on a uniform grid", "[flow2d][mms][time]") {
  // Measured 2026-12-22 (the quadratic face fluxes, the default): 1.78, 1.92 (the finest
  // difference 3.7e-4; the time-consistent smoothing changes none of these digits). Before them:
  // 1.80, 1.84 (1.87, 1.88 with corrector_tolerance 1e-7; 1.24, 1.20 with the convecting flux and
  // the upwind correction lagged at t^n instead of extrapolated to t^(n+1)).
  const auto [first, second, finest] = temporal_orders(DualMesh2d(square(33)), 1);
  CHECK(first > 1.75);
  CHECK(second > 1.75);
}

TEST_CASE("on a skewed grid two outer iterations are second order in time", "[flow2d][mms][time]") {
  // Measured 2026-12-22 with the defaults (the quadratic face fluxes, two non-orthogonal sweeps,
  // the non-orthogonal diffusion before every corrector): 2.09, 2.20 with two outer iterations
  // (differences 0.0047, 0.0011, 0.00024); with the time-consistent smoothing 2.10, 2.60
  // (0.00018 at the finest pair); 1.22, 1.34 with one (0.0018 at the finest pair, with the option
  // too: one iteration's shortfall is the lagged non-orthogonal part, not the smoothing). With the
  // linear face fluxes (the overset scheme) 2.33, 1.23 with two (0.0049, 0.00097, 0.00041): what
  // the finest pair kept from 2 there is the smoothing's dependence on dt (D = V / a_P), which the
  // option removes; the next test follows it to smaller steps. Before the non-orthogonal diffusion
  // was re-evaluated before the correctors (until 2026-12-21): 2.21, 1.47 and 1.33, 1.18 (linear
  // fluxes). Known defect 5, docs/flow-solver.md.
  const DualMesh2d mesh(skewed_block(33, 33));
  const auto [first, second, finest] = temporal_orders(mesh, 2, true);
  CHECK(first > 1.95);
  CHECK(second > 1.95);
  CHECK(finest < 2.0e-4);
  const auto [first_default, second_default, finest_default] = temporal_orders(mesh, 2);
  CHECK(first_default > 1.95);
  CHECK(second_default > 1.95);
  CHECK(finest_default < 2.6e-4);
  const auto [first_one, second_one, finest_one] = temporal_orders(mesh, 1);
  CHECK(first_one > 1.15);
  CHECK(second_one > 1.25);
  CHECK(finest_one < 2.0e-3);
}

namespace {

// The pressure after `steps` steps of dt of the manufactured flow above, less its mean (the closed
// square's level is free), and the correctors the steps took.
std::pair<std::vector<double>, int> unsteady_pressure(const DualMesh2d& mesh, double dt, int steps, FlowOptions o) {
  const auto flow_at_start = unsteady_flow(mesh, dt, o);
  IncompressibleFlow2d& flow = *flow_at_start;
  int correctors = 0;
  for (int s = 0; s < steps; ++s) correctors += flow.step().correctors;
  std::vector<double> p(flow.p().begin(), flow.p().end());
  double mean = 0;
  for (double x : p) mean += x / double(p.size());
  for (double& x : p) x -= mean;
  return {p, correctors};
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, std::abs(a[n] - b[n]));
  return d;
}

}  // namespace

// Known defect 11 (docs/flow-solver.md): the correctors stop on the velocity's change, so the
// pressure keeps what the last ones would still have changed, and it differs with their count.
// With FlowOptions::corrector_pressure_tolerance they also wait for the pressure to settle (to
// 1e-4 of |v|^2 here). Measured 2026-12-25, the largest difference from 20 correctors a step after
// 40 steps: velocity rule 4.8e-4 at dt 0.005 and 5.8e-5 at dt 0.00125 (two correctors every
// step), with the pressure rule 1.2e-4 and 3.8e-6 (126 and 86 correctors in all).
TEST_CASE("a tolerance on the correctors' pressure change makes the pressure independent of their count", "[flow2d][time]") {
  const DualMesh2d mesh(square(33));
  FlowOptions o;
  o.reynolds = 10;
  const int steps = 40;
  const double largest_v2 = M_PI * M_PI;  // |v0|^2 <= pi^2
  std::vector<double> off_velocity_rule, off_pressure_rule;
  for (const double dt : {0.005, 0.00125}) {
    FlowOptions many = o, pressure_rule = o;
    many.correctors = many.max_correctors = 20;
    pressure_rule.corrector_pressure_tolerance = 1e-4;
    const auto [reference, reference_count] = unsteady_pressure(mesh, dt, steps, many);
    const auto [velocity_only, velocity_count] = unsteady_pressure(mesh, dt, steps, o);
    const auto [settled, settled_count] = unsteady_pressure(mesh, dt, steps, pressure_rule);
    CHECK(settled_count > velocity_count);
    off_velocity_rule.push_back(largest_difference(velocity_only, reference));
    off_pressure_rule.push_back(largest_difference(settled, reference));
    UNSCOPED_INFO("dt " << dt << ": pressure off the 20-corrector run's: velocity rule " << off_velocity_rule.back() << " (" << velocity_count
                        << " correctors), with the pressure rule " << off_pressure_rule.back() << " (" << settled_count << ")");
  }
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(off_pressure_rule[i] < 1e-4 * largest_v2);
    CHECK(off_pressure_rule[i] < 0.5 * off_velocity_rule[i]);
  }
  CHECK(off_pressure_rule[1] < 0.1 * off_velocity_rule[1]);
}

// FlowOptions::early_pressure_tolerance: the first of two correctors is never a step's last, so
// at 1e-4 its pressure solve stops there; the second solves to 1e-8 from it. Continuity holds as
// tightly at the end of every step, and the pressure after 40 steps is the tight run's to within
// 1e-6 of |v|^2, for fewer pressure iterations. Measured 2026-12-25: 530 iterations against 745,
// the largest divergence 3.366e-10 both, the pressures 6.5e-6 apart (two correctors' own error,
// against 20, is 4.8e-4 in the test above).
TEST_CASE("a looser pressure solve in the correctors before the last keeps continuity and the pressure", "[flow2d][time]") {
  const DualMesh2d mesh(square(33));
  FlowOptions loose, tight;
  loose.reynolds = tight.reynolds = 10;
  loose.early_pressure_tolerance = 1e-4;
  const double dt = 0.005, largest_v2 = M_PI * M_PI;
  auto run = [&](const FlowOptions& o) {
    const auto flow = unsteady_flow(mesh, dt, o);
    int iterations = 0;
    double divergence = 0;
    for (int s = 0; s < 40; ++s) {
      const StepReport r = flow->step();
      iterations += r.pressure_iterations;
      divergence = std::max(divergence, r.divergence);
    }
    std::vector<double> p(flow->p().begin(), flow->p().end());
    double mean = 0;
    for (double x : p) mean += x / double(p.size());
    for (double& x : p) x -= mean;
    return std::tuple{p, iterations, divergence};
  };
  const auto [p_loose, its_loose, div_loose] = run(loose);
  const auto [p_tight, its_tight, div_tight] = run(tight);
  UNSCOPED_INFO("pressure iterations " << its_loose << " against " << its_tight << ", divergence " << div_loose << " against " << div_tight
                                       << ", pressure difference " << largest_difference(p_loose, p_tight));
  CHECK(its_loose < its_tight);
  CHECK(div_loose < 2 * div_tight + 1e-12);
  CHECK(largest_difference(p_loose, p_tight) < 1e-6 * largest_v2);
}

namespace {

// Largest velocity differences between the runs at dt = 0.04 / 2^i (i = 0 ... 5) on one grid.
std::vector<double> differences_to_small_steps(const DualMesh2d& mesh, FlowOptions o) {
  o.reynolds = 10;
  o.outer_iterations = 2;
  std::vector<std::vector<Eigen::Vector2d>> v;
  for (double dt = 0.04; dt > 0.001; dt /= 2) v.push_back(unsteady_run(mesh, dt, 0.48, o));
  std::vector<double> d;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) d.push_back(max_difference(v[i], v[i + 1]));
  UNSCOPED_INFO("differences " << d[0] << ", " << d[1] << ", " << d[2] << ", " << d[3] << ", " << d[4]);
  return d;
}

}  // namespace

TEST_CASE("on a skewed grid only the time-consistent smoothing converges as dt goes to zero", "[flow2d][mms][time]") {
  // The default Rhie-Chow smoothing's coefficient D = V / a_P tends to dt / c0. The continuity of a
  // step then holds the divergence of the averaged old node velocities, O(h^2), against a pressure
  // operator of size D: a pressure of O(h^2 / dt) that the node velocities follow. On one grid the
  // solution does not settle as dt -> 0. Measured 2026-12-22 on the skewed 33 x 33 grid, dt
  // 0.04 ... 0.00125: differences 0.0047, 0.0011, 0.00024, 0.00030, 0.00036 (at nodes next to a
  // wall), on 17 x 17 0.0039, 0.0020, 0.0021, 0.0022, 0.0023: the drift shrinks about as h^2.7
  // (0.0023 -> 0.00036; 0.2 % of the largest velocity at t = 0.48), but a study in dt on one grid
  // meets it. The time-consistent smoothing (Choi 1999) puts the old face fluxes in place of the
  // averaged old velocities: 0.0047, 0.0011, 0.00018, 0.000056, 0.000015 (orders 2.10, 2.60,
  // 1.69, 1.89). On the unit square neither drifts (0.0068 ... 1.3e-5, the same with and
  // without). The skewed grid is not the unit square, so there the flow is a forced one whose v0
  // does not vanish on the walls (an impulsive start); from rest it drifts the same (0.0069,
  // 0.0017, 0.00044, 0.00032, 0.00036; with the option ... 0.000079, 0.000019; a probe, 2026-12-22).
  // Known defect 5, docs/flow-solver.md.
  const DualMesh2d mesh(skewed_block(33, 33));
  FlowOptions consistent;
  consistent.time_consistent_smoothing = true;
  const std::vector<double> c = differences_to_small_steps(mesh, consistent);
  CHECK(std::log2(c[1] / c[4]) / 3 > 1.9);  // 2.06
  CHECK(c[4] < 2e-5);
  const std::vector<double> d = differences_to_small_steps(mesh, FlowOptions{});
  CHECK(d[4] < 4e-4);  // the drift's size (3.6e-4)
  CHECK(d[4] > d[2]);  // it grows as dt shrinks: when this fails, known defect 5's drift is gone
}

namespace {

// The steady form of the closed-square solution above (T = 1): walls at rest all round, the
// pressure cos(pi x) cos(pi y) non-trivial along them. Largest pressure errors on the boundary
// nodes and inside, after marching to a steady state. Known defect 4 in its smallest form: by
// default (no near-wall correction in a closed domain) the wall pressure converges at first order
// (17, 33, 65: 0.25, 0.108, 0.049, at x = 1/4 where the normal velocity curves most), the
// velocity at second order (0.044, 0.011, 0.0028). With FlowOptions::near_wall_closed: 0.074,
// 0.018, 0.0052 (and 0.0014 on 129), the velocity 0.014, 0.0054, 0.0018, 0.00052.
struct WallErrors {
  double p_wall = 0, p_inside = 0, v_max = 0;
  std::string where, where_inside, where_v;
  int steps = 0;
  double p_l2 = 0, v_l2 = 0;
};

WallErrors closed_square_errors(const StructuredBlock& block, double dt, bool near_wall_closed, bool quadratic = false) {
  const Unsteady m{0.1};
  const DualMesh2d mesh(block);
  FlowOptions o;
  o.reynolds = 10;
  o.time_step = dt;
  o.pressure_tolerance = o.momentum_tolerance = 1e-11;
  o.near_wall_closed = near_wall_closed;
  o.quadratic_face_fluxes = quadratic;
  IncompressibleFlow2d flow(mesh, std::vector<BoundaryCondition2d>(4), o);
  flow.set_source([m](const Eigen::Vector2d& x, double) { return m.source(x, 0.0); });
  int steps = 0;
  double change = 0;
  for (; steps < 3000; ++steps)
    if ((change = flow.step().velocity_change) < 1e-10) break;
  std::printf("  |dv/dt| %.3e after %d steps\n", change, steps);
  std::fflush(stdout);
  auto exact_p = [](const Eigen::Vector2d& x) { return std::cos(M_PI * x.x()) * std::cos(M_PI * x.y()); };
  double offset = 0, volume = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) offset += (flow.p()[k] - exact_p(mesh.point(k))) * mesh.volume(k), volume += mesh.volume(k);
  offset /= volume;
  WallErrors e;
  e.steps = steps;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    const double dp = std::abs(flow.p()[k] - offset - exact_p(mesh.point(k)));
    if (mesh.on_boundary(k) && dp > e.p_wall) e.where = mesh.describe(k);
    if (!mesh.on_boundary(k) && dp > e.p_inside) e.where_inside = mesh.describe(k);
    (mesh.on_boundary(k) ? e.p_wall : e.p_inside) = std::max(mesh.on_boundary(k) ? e.p_wall : e.p_inside, dp);
    const double dv = (Eigen::Vector2d(flow.u()[k], flow.v()[k]) - Unsteady::v0(mesh.point(k))).cwiseAbs().maxCoeff();
    if (dv > e.v_max) e.where_v = mesh.describe(k);
    e.v_max = std::max(e.v_max, dv);
    e.p_l2 += dp * dp * mesh.volume(k), e.v_l2 += dv * dv * mesh.volume(k);
  }
  return e;
}

}  // namespace

TEST_CASE("a closed square's wall pressure converges at second order with the near-wall correction", "[flow2d][mms]") {
  // Without the quadratic face fluxes, 17 -> 33 (2 s): 0.074 -> 0.018 with it, order 2.0; 0.25 ->
  // 0.108 without, order 1.2. With them (the default since 2026-12-22) the wall rows' error is
  // that of the correction without it: 0.0569 -> 0.0182 (order 1.64; 33 -> 65 0.00537, 1.76),
  // and 0.0564 -> 0.0182 with it; unit_tests "[wall_pressure]" for 65.
  struct Walls {
    double order, fine;
  };
  auto walls = [](bool near_wall_closed, bool quadratic) {
    const WallErrors coarse = closed_square_errors(square(17), 0.05, near_wall_closed, quadratic),
                     fine = closed_square_errors(square(33), 0.05, near_wall_closed, quadratic);
    UNSCOPED_INFO("near_wall_closed " << near_wall_closed << ", quadratic " << quadratic << ": wall pressure " << coarse.p_wall << " -> "
                                      << fine.p_wall << " (" << fine.where << "), inside " << coarse.p_inside << " -> " << fine.p_inside
                                      << ", velocity " << coarse.v_max << " -> " << fine.v_max);
    CHECK(fine.steps < 3000);
    return Walls{std::log2(coarse.p_wall / fine.p_wall), fine.p_wall};
  };
  const Walls with = walls(true, false), without = walls(false, false), quadratic = walls(false, true);
  CHECK(with.order > 1.9);
  CHECK(without.order < 1.4);  // known defect 4 where both are off
  CHECK(quadratic.order > 1.6);
  CHECK(quadratic.fine < 0.2 * without.fine);
  CHECK(quadratic.fine < 1.05 * with.fine);
}

// The continuity residual the progress line logs is that of the rows the pressure equation
// solved: on an O-grid with a far field, near-wall rows and the quadratic face fluxes (the
// defaults) it once left out the wall rows' own version of the quadratic part and logged 0.19
// per unit volume at the front stagnation point, where the solved row held to 1e-10 (the solution
// was not affected).
TEST_CASE("the logged continuity residual is the solved rows' at a cylinder's wall", "[flow2d]") {
  const config::Section grid = config::check("kind: cylinder_ogrid\nradius: 0.5\nouter_radius: 8\nni: 25\nnj: 49\nnk: 1\nwall_spacing: 0.03\n",
                                             "test.yaml", generate_section_spec(), ".");
  const DualMesh2d mesh(generate_grid(grid, "cylinder").at(0));
  std::vector<BoundaryCondition2d> bc(static_cast<std::size_t>(mesh.patch_count()), BoundaryCondition2d::wall());
  bc[static_cast<std::size_t>(DualMesh2d::patch(0, Side::IMax))] = BoundaryCondition2d::far_field(Eigen::Vector2d(1, 0));
  FlowOptions o;
  o.reynolds = 40;
  o.time_step = 0.1;
  o.momentum_tolerance = o.pressure_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, bc, o);
  // What is left is the far field's outflow, taken from the velocity of the last corrector: 5e-5
  // in the start's transient, 8e-7 at step 40 and falling (0.25 throughout when it was wrong).
  double largest = 0, last = 0;
  for (int s = 0; s < 40; ++s) largest = std::max(largest, last = flow.step().divergence);
  CHECK(largest < 1e-4);
  CHECK(last < 1e-6);
}

// unit_tests "[wall_pressure]" (hidden: 17, 33, 65 with and without the correction, with and
// without the quadratic face fluxes, 40 s).
TEST_CASE("wall pressure of a closed square, three grids", "[.][wall_pressure]") {
  for (bool quadratic : {false, true})
  for (bool near_wall_closed : {false, true})
    for (int n : {17, 33, 65}) {
      const double h = 1.0 / (n - 1);
      const WallErrors e = closed_square_errors(square(n), std::min(0.05, 10 * h * h / 0.1), near_wall_closed, quadratic);
      std::printf("quadratic %d, near_wall_closed %d, %d: %d steps: pressure error on the walls %.4e (%s), inside %.4e (%s); velocity %.4e (%s); L2 p %.4e v %.4e\n",
                  quadratic, near_wall_closed, n, e.steps, e.p_wall, e.where.c_str(), e.p_inside, e.where_inside.c_str(), e.v_max, e.where_v.c_str(),
                  std::sqrt(e.p_l2), std::sqrt(e.v_l2));
      std::fflush(stdout);
    }
}
