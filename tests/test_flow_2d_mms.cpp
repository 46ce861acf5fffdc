// The 2D incompressible solver's steady manufactured solutions: observed orders in space on the
// unit square, the warped and the skewed squares (known defect 9 and the quadratic face fluxes),
// the steady state's independence of where the march starts and of the pseudo-time step, and
// third-order upwind convection.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "grids_2d.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/mesh/dual_mesh.hpp"

using namespace towtank;
using test::rectangle;
using test::skewed_block;
using test::square;

namespace {

// Manufactured steady solution: u = sin(pi x) cos(pi y), v = -cos(pi x) sin(pi y) (divergence
// free), p = sin(pi x) sin(pi y) / 2, with the body force S = (v.grad)v + grad p - nu lap v.
struct Errors {
  double u_max, u_l2, p_max, p_l2;
  int steps = 0;  // pseudo-time steps marched (to |dv/dt| < Marching::tolerance)
  std::string where = {};  // the largest pressure error's node
};

// How the steady solution is reached: the pseudo-time step (the largest, with local steps) and
// the options that change the discrete steady state or the march.
struct Marching {
  double dt = 0.05;
  Convection convection = Convection::Upwind2;
  bool time_consistent_smoothing = true;
  double local_number = 0;  // FlowOptions::local_viscous_number
  bool near_wall_closed = false;
  // FlowOptions::quadratic_face_fluxes, on by default in the solver since 2026-12-22; off here,
  // the scheme most of these tests' bounds were set on. The skewed grid's test below runs both.
  bool quadratic_fluxes = false;
  // Start from the exact solution rather than from rest (the same steady state: test "... from
  // rest or from the exact solution ..."); march until |dv/dt| < tolerance or max_steps.
  bool from_exact = false;
  double tolerance = 1e-10;
  int max_steps = 5000;
};

Errors manufactured_errors(const StructuredBlock& block, double nu, Marching how = {}) {
  const double pi = M_PI;
  auto exact_v = [pi](const Eigen::Vector2d& x) {
    return Eigen::Vector2d(std::sin(pi * x.x()) * std::cos(pi * x.y()), -std::cos(pi * x.x()) * std::sin(pi * x.y()));
  };
  auto exact_p = [pi](const Eigen::Vector2d& x) { return 0.5 * std::sin(pi * x.x()) * std::sin(pi * x.y()); };
  const DualMesh2d mesh(block);
  std::vector<BoundaryCondition2d> sides(4);
  for (auto& s : sides) s = BoundaryCondition2d::inlet(exact_v);
  FlowOptions o;
  o.reynolds = 1 / nu;
  o.time_step = how.dt;
  o.pressure_tolerance = o.momentum_tolerance = 1e-11;
  o.convection = how.convection;
  o.time_consistent_smoothing = how.time_consistent_smoothing;
  o.local_viscous_number = how.local_number;
  o.near_wall_closed = how.near_wall_closed;
  o.quadratic_face_fluxes = how.quadratic_fluxes;
  IncompressibleFlow2d flow(mesh, sides, o);
  flow.set_source([pi, nu](const Eigen::Vector2d& x, double) {
    const double sx = std::sin(pi * x.x()), cx = std::cos(pi * x.x()), sy = std::sin(pi * x.y()), cy = std::cos(pi * x.y());
    return Eigen::Vector2d(pi * sx * cx + 0.5 * pi * cx * sy + 2 * pi * pi * nu * sx * cy,
                           pi * sy * cy + 0.5 * pi * sx * cy - 2 * pi * pi * nu * cx * sy);
  });
  if (how.from_exact)
    for (std::size_t k = 0; k < mesh.nodes(); ++k) {
      const Eigen::Vector2d v = exact_v(mesh.point(k));
      flow.u()[k] = v.x(), flow.v()[k] = v.y(), flow.p()[k] = exact_p(mesh.point(k));
    }
  int steps = 0;
  for (; steps < how.max_steps; ++steps)
    if (flow.step().velocity_change < how.tolerance) break;
  double offset = 0, volume = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) offset += (flow.p()[k] - exact_p(mesh.point(k))) * mesh.volume(k), volume += mesh.volume(k);
  offset /= volume;
  Errors e{0, 0, 0, 0, steps};
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    const Eigen::Vector2d dv = Eigen::Vector2d(flow.u()[k], flow.v()[k]) - exact_v(mesh.point(k));
    const double dp = flow.p()[k] - offset - exact_p(mesh.point(k));
    e.u_max = std::max(e.u_max, dv.cwiseAbs().maxCoeff());
    e.u_l2 += dv.squaredNorm() * mesh.volume(k);
    if (std::abs(dp) > e.p_max) e.where = mesh.describe(k);
    e.p_max = std::max(e.p_max, std::abs(dp));
    e.p_l2 += dp * dp * mesh.volume(k);
  }
  e.u_l2 = std::sqrt(e.u_l2 / volume);
  e.p_l2 = std::sqrt(e.p_l2 / volume);
  return e;
}

}  // namespace

TEST_CASE("a manufactured solution converges at second order in pressure, 1.8 in velocity", "[flow2d][mms]") {
  const Errors coarse = manufactured_errors(square(33), 0.1), fine = manufactured_errors(square(65), 0.1);
  const double order_u_max = std::log2(coarse.u_max / fine.u_max), order_u_l2 = std::log2(coarse.u_l2 / fine.u_l2);
  const double order_p_max = std::log2(coarse.p_max / fine.p_max), order_p_l2 = std::log2(coarse.p_l2 / fine.p_l2);
  SUCCEED("observed orders 33 -> 65: velocity max " << order_u_max << ", L2 " << order_u_l2 << "; pressure max " << order_p_max
                                                     << ", L2 " << order_p_l2 << " (errors " << fine.u_max << ", " << fine.p_max << ")");
  // Targets (issue 5): >= 1.9 for velocity, >= 1.8 for pressure, L2 and max. Pressure meets them
  // here (2.05, 2.13); velocity gives 1.82, 1.81 on this pair, pre-asymptotic: 65 -> 129 gives
  // 1.92, 1.92 ("[mms2d]", scripts/validate.sh mms2d). The bounds below guard this pair.
  CHECK(order_u_l2 >= 1.75);
  CHECK(order_u_max >= 1.75);
  CHECK(order_p_l2 >= 1.8);
  CHECK(order_p_max >= 1.8);
}

TEST_CASE("a manufactured solution on a skewed and stretched grid with curved sides converges at second order", "[flow2d][mms]") {
  // The issue's targets on the tests' skewed grid (sheared by 0.3, stretched 4:1 in y, its sides
  // curved), 17 -> 33: with the near-wall correction (the square is closed) and local pseudo-time
  // steps (nu dt_k / h_k^2 <= 4, dt <= 1), with the solver's default scheme (the quadratic face
  // fluxes and the corner rows' quadratic parts, edge_rows.cpp) and without (the scheme of overset
  // grids). Measured 2026-12-22: with them velocity max 2.23, L2 2.33; pressure max 2.29, L2 2.43;
  // 0.0163 on 33 x 33 (with the quadratic fluxes but the corners' near-wall rows: 1.74, 0.0233);
  // without them (2026-12-21) 1.96, 1.97; 2.24, 2.09; 0.014.
  const bool quadratic = GENERATE(true, false);
  const Marching how{.dt = 1, .local_number = 4, .near_wall_closed = true, .quadratic_fluxes = quadratic};
  const Errors coarse = manufactured_errors(skewed_block(17, 17), 0.1, how), fine = manufactured_errors(skewed_block(33, 33), 0.1, how);
  const double order_u_max = std::log2(coarse.u_max / fine.u_max), order_u_l2 = std::log2(coarse.u_l2 / fine.u_l2);
  const double order_p_max = std::log2(coarse.p_max / fine.p_max), order_p_l2 = std::log2(coarse.p_l2 / fine.p_l2);
  INFO("quadratic face fluxes " << quadratic << "; observed orders 17 -> 33: velocity max " << order_u_max << ", L2 " << order_u_l2
                                << "; pressure max " << order_p_max << ", L2 " << order_p_l2 << "; steps " << coarse.steps << ", " << fine.steps);
  CHECK(order_u_max >= 1.9);
  CHECK(order_u_l2 >= 1.9);
  CHECK(order_p_max >= 1.8);
  CHECK(order_p_l2 >= 1.8);
  CHECK(fine.u_max < 0.004);
  CHECK(fine.p_max < (quadratic ? 0.018 : 0.015));
}

TEST_CASE("with quadratic face fluxes the pressure converges at second order by the corners of cells that are not square", "[flow2d][mms]") {
  // Known defect 9 in its simplest form: a uniform grid of 1 x 1.6 cells on [0, 1] x [0, 1.6],
  // nu = 1 (the error is viscous, in proportion to nu). The continuity rows' O(h^2) truncation,
  // (h_x^2 u_xxx + h_y^2 v_yyy) / 6, does not vanish at the corners; a Stokes corner with a
  // divergence there has a pressure ~ log r, and the largest pressure error, next to a corner,
  // converged as h^2 |ln h|. With FlowOptions::quadratic_face_fluxes the truncation is O(h^4).
  // Each grid marched from the exact solution to |dv/dt| < 1e-8. Measured 2026-12-22 (with the
  // corner rows' quadratic parts, edge_rows.cpp): pressure max 0.0495 -> 0.0151 (order 1.71, at
  // (0, 1)) without, 0.0309 -> 0.00785 (1.98, at (0, 1)) with; with them pressure L2 2.27,
  // velocity max 2.01, L2 1.94; 126 and 439 steps. Before the corner rows' parts: 2.04 with.
  Marching how{.dt = 1, .local_number = 2, .near_wall_closed = true, .from_exact = true, .tolerance = 1e-8};
  const Errors coarse = manufactured_errors(rectangle(33, 1.6), 1.0, how), fine = manufactured_errors(rectangle(65, 1.6), 1.0, how);
  how.quadratic_fluxes = true;
  const Errors coarse_q = manufactured_errors(rectangle(33, 1.6), 1.0, how), fine_q = manufactured_errors(rectangle(65, 1.6), 1.0, how);
  auto order = [](double c, double f) { return std::log2(c / f); };
  const double p_max = order(coarse.p_max, fine.p_max), p_max_q = order(coarse_q.p_max, fine_q.p_max);
  WARN("pressure max 33 -> 65: " << coarse.p_max << " -> " << fine.p_max << " at " << fine.where << ", order " << p_max << "; with quadratic fluxes "
                                 << coarse_q.p_max << " -> " << fine_q.p_max << " at " << fine_q.where << ", order " << p_max_q
                                 << "; pressure L2 order " << order(coarse_q.p_l2, fine_q.p_l2) << ", velocity max, L2 " << order(coarse_q.u_max, fine_q.u_max)
                                 << ", " << order(coarse_q.u_l2, fine_q.u_l2) << "; steps " << coarse_q.steps << ", " << fine_q.steps);
  CHECK(p_max < 1.8);  // the defect the option removes
  CHECK(p_max_q >= 1.9);
  CHECK(order(coarse_q.p_l2, fine_q.p_l2) >= 1.9);
  CHECK(order(coarse_q.u_max, fine_q.u_max) >= 1.9);
  CHECK(order(coarse_q.u_l2, fine_q.u_l2) >= 1.9);
  CHECK(fine_q.p_max < fine.p_max);
}

TEST_CASE("the manufactured solution's steady state is the same from rest or from the exact solution", "[flow2d][mms]") {
  // The finer grids' studies start from the exact solution (Marching::from_exact): only the
  // O(h^2) difference to the discrete steady state has to decay. That state must not depend on
  // where the march starts. Measured 2026-12-21 on the skewed 17 x 17 grid: every error equal to
  // 1e-9, steady after 34 and 25 steps.
  const Marching rest{.dt = 1, .local_number = 4, .near_wall_closed = true};
  Marching exact = rest;
  exact.from_exact = true;
  const StructuredBlock block = skewed_block(17, 17);
  const Errors a = manufactured_errors(block, 0.1, rest), b = manufactured_errors(block, 0.1, exact);
  INFO("from rest: " << a.steps << " steps, velocity max " << a.u_max << ", pressure max " << a.p_max << "; from the exact solution: " << b.steps
                     << " steps, " << b.u_max << ", " << b.p_max);
  CHECK(std::abs(a.u_max - b.u_max) < 1e-9);
  CHECK(std::abs(a.u_l2 - b.u_l2) < 1e-9);
  CHECK(std::abs(a.p_max - b.p_max) < 1e-9);
  CHECK(std::abs(a.p_l2 - b.p_l2) < 1e-9);
  CHECK(b.steps < a.steps);
}

TEST_CASE("with the time-consistent pressure smoothing a steady state hardly depends on the pseudo-time step", "[flow2d][mms]") {
  // The manufactured solution on the skewed 17 x 17 grid marched to |dv/dt| < 1e-10 at dt 0.02
  // and 0.1. The smoothing's coefficient D = V / a_P shrinks with dt; carried through the time
  // derivative (Choi 1999) it is V / (a_P - V c0 / dt) in a steady state, free of dt where the two
  // nodes of a face have the same D (the face takes their mean). Measured: the largest pressure
  // error changes by 1.2e-4 between the two steps, 3.8e-3 without.
  const StructuredBlock block = skewed_block(17, 17);
  const Errors small = manufactured_errors(block, 0.1, {.dt = 0.02}), large = manufactured_errors(block, 0.1, {.dt = 0.1});
  const Errors small_off = manufactured_errors(block, 0.1, {.dt = 0.02, .time_consistent_smoothing = false}),
               large_off = manufactured_errors(block, 0.1, {.dt = 0.1, .time_consistent_smoothing = false});
  const double change = std::max(std::abs(small.u_max - large.u_max), std::abs(small.p_max - large.p_max)),
               change_off = std::max(std::abs(small_off.u_max - large_off.u_max), std::abs(small_off.p_max - large_off.p_max));
  SUCCEED("largest pressure error at dt 0.02 and 0.1: " << small.p_max << ", " << large.p_max << " (without: " << small_off.p_max << ", "
                                                        << large_off.p_max << "); change " << change << " (without: " << change_off << ")");
  CHECK(change < 2e-4);
  CHECK(change < change_off / 10);
}

TEST_CASE("third-order upwind-biased convection: smaller errors than second-order upwind where convection dominates", "[flow2d][mms]") {
  // nu = 0.005 (cell Peclet numbers 3-6): the convective truncation error dominates.
  const double nu = 0.005;
  const auto run = [nu](int n, Convection c) { return manufactured_errors(square(n), nu, {.convection = c}); };
  const Errors u2c = run(17, Convection::Upwind2), u2f = run(33, Convection::Upwind2);
  const Errors u3c = run(17, Convection::Upwind3), u3f = run(33, Convection::Upwind3);
  const double o2 = std::log2(u2c.u_max / u2f.u_max), o3 = std::log2(u3c.u_max / u3f.u_max), o3_l2 = std::log2(u3c.u_l2 / u3f.u_l2);
  WARN("velocity max error 17 / 33: upwind2 " << u2c.u_max << " / " << u2f.u_max << " (order " << o2 << "), upwind3 " << u3c.u_max << " / "
                                               << u3f.u_max << " (order " << o3 << ", L2 " << o3_l2 << "); pressure max upwind3 "
                                               << u3c.p_max << " / " << u3f.p_max);
  CHECK(u3f.u_max < 0.5 * u2f.u_max);
  CHECK(u3f.u_l2 < 0.5 * u2f.u_l2);
  CHECK(o3 >= 1.9);
  CHECK(o3_l2 >= 1.9);
}

TEST_CASE("the manufactured solution on finer squares, 33 -> 65 -> 129", "[.][mms2d]") {
  // scripts/validate.sh mms2d: is defect 2 (velocity order 1.81 from 33 to 65) pre-asymptotic?
  // The time step (a pseudo-time here) keeps nu dt / h^2 = 12.8 on every grid: at the CI test's
  // dt = 0.05 the 129^2 grid has 82 and the near-wall mode of known defect 1 grows.
  auto run = [](int n) { return manufactured_errors(square(n), 0.1, {.dt = 12.8 / (0.1 * (n - 1) * (n - 1))}); };
  const Errors e33 = run(33), e65 = run(65), e129 = run(129);
  for (const auto& [name, c, f] : {std::tuple{"33 -> 65", e33, e65}, std::tuple{"65 -> 129", e65, e129}})
    WARN("observed orders " << name << ": velocity max " << std::log2(c.u_max / f.u_max) << ", L2 " << std::log2(c.u_l2 / f.u_l2) << "; pressure max "
                            << std::log2(c.p_max / f.p_max) << ", L2 " << std::log2(c.p_l2 / f.p_l2));
  CHECK(std::log2(e65.u_max / e129.u_max) >= 1.9);
  CHECK(std::log2(e65.u_l2 / e129.u_l2) >= 1.9);
  CHECK(std::log2(e65.p_max / e129.p_max) >= 1.8);
  CHECK(std::log2(e65.p_l2 / e129.p_l2) >= 1.8);
}

namespace {
StructuredBlock warped_square(int n) {  // the known defect's grid (docs/flow-solver.md)
  StructuredBlock b("warped", n, n, 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double s = double(i) / (n - 1), t = double(j) / (n - 1);
      b.set_point(i, j, 0, {s + 0.12 * std::sin(2 * M_PI * s) * std::sin(M_PI * t), t + 0.12 * std::sin(M_PI * s) * std::sin(2 * M_PI * t), 0});
    }
  return b;
}

// The issue's targets on 33 -> 65 (hidden, minutes): `local` pseudo-time steps, the near-wall
// correction (the squares are closed), with or without the quadratic face fluxes.
void check_issue_targets_2d(const std::function<StructuredBlock(int)>& grid, double local, bool quadratic = false) {
  const Marching how{.dt = 1, .local_number = local, .near_wall_closed = true, .quadratic_fluxes = quadratic};
  const Errors coarse = manufactured_errors(grid(33), 0.1, how), fine = manufactured_errors(grid(65), 0.1, how);
  const double u_max = std::log2(coarse.u_max / fine.u_max), u_l2 = std::log2(coarse.u_l2 / fine.u_l2);
  const double p_max = std::log2(coarse.p_max / fine.p_max), p_l2 = std::log2(coarse.p_l2 / fine.p_l2);
  WARN("observed orders 33 -> 65: velocity max " << u_max << ", L2 " << u_l2 << "; pressure max " << p_max << ", L2 " << p_l2
                                               << " (errors: velocity max " << coarse.u_max << " -> " << fine.u_max << ", pressure max "
                                               << coarse.p_max << " -> " << fine.p_max << " at " << fine.where << "; steady after "
                                               << coarse.steps << " / " << fine.steps << " steps)");
  CHECK(u_max >= 1.9);
  CHECK(u_l2 >= 1.9);
  CHECK(p_max >= 1.8);
  CHECK(p_l2 >= 1.8);
}
}  // namespace

// Known defect 1's grid: with one step everywhere (dt 0.05) 65 x 65 did not settle. Measured
// 2026-12-21 (N = 4; 65 x 65 steady after 1259 steps): velocity max 2.16, L2 2.08; pressure max
// 2.04, L2 2.05. Without the near-wall correction the pressure max order is 1.40.
TEST_CASE("manufactured solution on the warped square, 33 -> 65", "[.][mms_warped]") { check_issue_targets_2d(warped_square, 4); }

// The CI test's grid refined once more, with the quadratic face fluxes (known defect 9,
// docs/flow-solver.md). Measured 2026-12-22 (about a minute): velocity max 2.09, L2 2.08; pressure
// max 1.89 (0.0232815 -> 0.00627351, at the corner node (0, 0)), L2 2.31; steady after 292 / 1318
// steps. Without them (measured 2026-12-21, N = 2; at 4 65 x 65 does not settle):
// velocity max 2.00, L2 2.00; pressure L2 1.94, but max 0.94 (0.0140 -> 0.0073, on 65 x 65 at
// (1, 2), next to the 41-degree corner (0, 0)).
TEST_CASE("manufactured solution on the skewed square, 33 -> 65", "[.][mms_skewed]") {
  check_issue_targets_2d([](int n) { return skewed_block(n, n); }, 2, true);
}

// Known defect 9's pedestal by the acute corner, on grids a march from rest does not reach here
// (257 x 257: about 17000 steps), with the quadratic face fluxes that remove it (TT_LINEAR_FLUXES=1:
// without). From the exact solution the pedestal settles within tens of steps (129 x 129:
// 0.00297 after 60 steps, as after the 4316 steps from rest), while the slow global modes that
// keep |dv/dt| up hardly touch it; each grid is marched 60 and 120 steps and the two must agree
// to 1 %. About 5 minutes. Without the quadratic fluxes (measured 2026-12-21): 0.0073154 /
// 0.00295819 / 0.00101512 at (1, 2) (60 steps: 0.00731156 / 0.00294192 / 0.00101755), orders
// 1.31 and 1.54, an h^2 |ln h| form. With them (2026-12-22, 5 minutes): 0.00627421 / 0.00160531 /
// 0.000405181 at the corner node (0, 0) (60 steps: 0.00627751 / 0.00160861 / 0.000406605),
// orders 1.97 and 1.99. With the corner rows' quadratic parts too (edge_rows.cpp; the default
// since later on 2026-12-22): 0.00386211 at (0, 0) / 0.000978524 at (n-1, n-2) / 0.000255268 at
// (n-1, n-2) (60 steps: 0.00386541 / 0.000977623 / 0.000254253), orders 1.98 and 1.94: 38 %
// smaller, the largest error on the finer two next to the corner opposite (0, 0).
TEST_CASE("the skewed square's largest pressure error, 65 -> 257", "[.][mms_skewed_corner]") {
  std::vector<double> largest;
  const bool quadratic = std::getenv("TT_LINEAR_FLUXES") == nullptr;
  for (int n : {65, 129, 257}) {
    Marching how{.dt = 1, .local_number = 2, .near_wall_closed = true, .quadratic_fluxes = quadratic, .from_exact = true, .tolerance = 0, .max_steps = 60};
    const Errors early = manufactured_errors(skewed_block(n, n), 0.1, how);
    how.max_steps = 120;
    const Errors later = manufactured_errors(skewed_block(n, n), 0.1, how);
    WARN(n << " x " << n << ": pressure max " << early.p_max << " after 60 steps, " << later.p_max << " after 120, at " << later.where
           << "; pressure L2 " << later.p_l2 << ", velocity max " << later.u_max);
    CHECK(std::abs(later.p_max - early.p_max) < 0.01 * later.p_max);
    largest.push_back(later.p_max);
  }
  for (std::size_t g = 1; g < largest.size(); ++g) {
    const double order = std::log2(largest[g - 1] / largest[g]);
    WARN("observed orders " << (32 << g) + 1 << " -> " << (64 << g) + 1 << ": pressure max " << order);
    if (g + 1 == largest.size()) CHECK(order >= 1.8);
  }
}


// Known defect 9's study: which feature of the skewed grid makes the largest pressure error
// converge as h^2 |ln h|, and that the quadratic face fluxes remove it. Each grid is started from
// the exact solution and marched 60 steps (the error next to a corner settles in tens of steps;
// [mms_skewed_corner]), on 33 ... 257, with and without them. About 15 minutes. Measured
// 2026-12-22 (docs/flow-solver.md, known defect 9): pressure max orders on the three pairs,
// without / with: skewed 0.94 1.31 1.53 / 1.89 1.96 1.98; stretched only 1.70 1.74 1.76 /
// 1.99 1.95 1.96; 1 x 1.6 cells (nu = 1) 1.71 1.73 1.68 / 2.04 2.01 2.00; square 2.02 1.97
// 1.97 / 2.02 1.96 1.97.
// Re-run later that day with the corner rows' quadratic parts (edge_rows.cpp, 10 minutes), with:
// skewed 2.07 1.98 1.94 (0.0163 ... 0.000254); stretched only 2.07 1.98 1.98; 1 x 1.6 cells 1.98
// 1.99 1.99; square 2.02 1.96 1.97 (without: the same as above).
TEST_CASE("which grid feature makes the pressure max converge as h^2 |ln h|", "[.][mms_grid_features]") {
  struct Variant {
    const char* name;
    double shear, wave, bump, stretch, height, nu;
  };
  const Variant variants[] = {{"the skewed grid", 0.3, 0.1, 0.15, 0.6, 1, 0.1},
                              {"its 4:1 stretching alone (orthogonal)", 0, 0, 0, 0.6, 1, 0.1},
                              {"uniform 1 x 1.6 cells", 0, 0, 0, 0, 1.6, 1.0},
                              {"the unit square", 0, 0, 0, 0, 1, 0.1}};
  for (const Variant& g : variants)
    for (bool quadratic : {false, true}) {
      std::vector<double> largest;
      for (int n : {33, 65, 129, 257}) {
        StructuredBlock b("variant", n, n, 1);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const double s = double(i) / (n - 1), t = double(j) / (n - 1), yt = t + g.stretch * (t * t - t);
            b.set_point(i, j, 0, {s + g.bump * std::sin(M_PI * s) * std::sin(M_PI * t) + g.shear * yt, g.height * yt + g.wave * std::sin(2 * M_PI * s), 0});
          }
        const Marching how{.dt = 1, .local_number = 2, .near_wall_closed = true, .quadratic_fluxes = quadratic, .from_exact = true, .tolerance = 0, .max_steps = 60};
        largest.push_back(manufactured_errors(b, g.nu, how).p_max);
      }
      const double last = std::log2(largest[2] / largest[3]);
      WARN(g.name << (quadratic ? ", quadratic face fluxes" : "") << ": observed orders " << std::log2(largest[0] / largest[1]) << ", "
                  << std::log2(largest[1] / largest[2]) << ", " << last << " (pressure max " << largest[0] << ", " << largest[1] << ", "
                  << largest[2] << ", " << largest[3] << " on 33 ... 257)");
      if (quadratic) CHECK(last >= 1.9);
    }
}
