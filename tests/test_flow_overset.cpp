// The flow solver on overset grids (static): the connectivity (DCI) mapped onto the mesh's nodes,
// free-stream preservation through an overlap, and a manufactured solution across it converging at
// second order like one grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "shared/error.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/overset/overset_nodes.hpp"
#include "suggar_like/connectivity_engine.hpp"

using namespace towtank;
using namespace towtank::connectivity;

namespace {

// [0, length] x [0, 1], uniform, ni x nj.
StructuredBlock box(const std::string& name, int ni, int nj, double length) {
  StructuredBlock b(name, ni, nj, 1);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) b.set_point(i, j, 0, {length * i / (ni - 1.0), j / (nj - 1.0), 0});
  return b;
}

// A square patch of half-width `half` about `centre`, turned by `angle`, its grid lines waved by
// `wave` of the half-width (0: a uniform grid of parallelograms), with n x n points.
StructuredBlock patch(int n, const Eigen::Vector2d& centre, double half, double angle, double wave) {
  StructuredBlock b("patch", n, n, 1);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = -1 + 2.0 * i / (n - 1), e = -1 + 2.0 * j / (n - 1);
      const double x = half * (a + wave * std::sin(M_PI * e)), y = half * (e + wave * std::sin(M_PI * a));
      b.set_point(i, j, 0, {centre.x() + c * x - s * y, centre.y() + s * x + c * y, 0});
    }
  return b;
}

// A background [0, length] x [0, 1] with n points across and the turned patch (finer by 4/3,
// `half` its half-width) over it at `centre`: the patch's sides are overset, so its outer layers
// take their values from the background, and the background's points under it take theirs from
// the patch near its edge and are holes further in (overlap minimisation).
Assembly background_with_patch(int n, double length, const Eigen::Vector2d& centre, double half, double wave = 0.05) {
  Assembly a;
  a.source = "background_with_patch";
  AssemblyGrid p;
  p.entry = "patch";
  p.block = patch(static_cast<int>(std::lround(2 * half * (n - 1) * 4 / 3.0)) + 1, centre, half, 0.5, wave);
  for (int f = 0; f < 4; ++f) p.faces[static_cast<std::size_t>(f)] = FaceKind::Overset;
  p.faces[KMin] = p.faces[KMax] = FaceKind::None;
  AssemblyGrid bg;
  bg.entry = "background";
  bg.block = box("background", static_cast<int>(std::lround(length * (n - 1))) + 1, n, length);
  for (int f = 0; f < 4; ++f) bg.faces[static_cast<std::size_t>(f)] = FaceKind::FarField;
  a.grids = {p, bg};
  return a;
}

Assembly square_with_patch(int n) { return background_with_patch(n, 1, {0.5, 0.48}, 0.25); }

DualMesh2d overset_mesh(const Assembly& a) {
  std::vector<StructuredBlock> blocks;
  std::vector<int> groups;
  for (const AssemblyGrid& g : a.grids) blocks.push_back(g.block), groups.push_back(static_cast<int>(groups.size()));
  return DualMesh2d(blocks, {}, groups);
}

// Patches of the patch grid overset, of the background `outer`.
std::vector<BoundaryCondition2d> sides(const BoundaryCondition2d& outer) {
  std::vector<BoundaryCondition2d> s(8, outer);
  for (int k = 0; k < 4; ++k) s[static_cast<std::size_t>(k)] = BoundaryCondition2d::overset();
  return s;
}

}  // namespace

TEST_CASE("overset nodes: the connectivity on the mesh's nodes, its donors' weights summing to one", "[overset]") {
  const Assembly a = square_with_patch(33);
  const DomainConnectivity dci = assemble_once(a);
  const DualMesh2d mesh = overset_mesh(a);
  CHECK(mesh.nodes() == a.grids[0].block.point_count() + a.grids[1].block.point_count());  // no node shared across grids
  const OversetNodes o = overset_nodes(mesh, dci, "test", false, DonorOrder::Linear);
  CHECK(o.receptors.size() == dci.receptors.size());
  CHECK(o.count(NodeRole::Receptor) == dci.receptors.size());
  REQUIRE(o.receptors.size() > 0);
  for (std::size_t r = 0; r < o.receptors.size(); ++r) {
    double sum = 0;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (std::size_t e = o.donor_start[r]; e < o.donor_start[r + 1]; ++e) {
      sum += o.donors[e].second;
      x += o.donors[e].second * mesh.point(o.donors[e].first);
      CHECK(o.role[o.donors[e].first] != NodeRole::Hole);
    }
    CHECK(sum == Approx(1).margin(1e-12));
    CHECK((x - mesh.point(o.receptors[r])).norm() < 1e-10);  // bilinear weights reproduce the position
  }
  // Quadratic donors: weights summing to 1, reproducing positions to O(h^3) (the patch's grid
  // lines are curved; the background's uniform lines exactly).
  const OversetNodes q = overset_nodes(mesh, dci, "test");
  REQUIRE(q.receptors == o.receptors);
  double worst_sum = 0, worst_position = 0;
  std::size_t wider = 0;
  for (std::size_t r = 0; r < q.receptors.size(); ++r) {
    double sum = 0;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (std::size_t e = q.donor_start[r]; e < q.donor_start[r + 1]; ++e) sum += q.donors[e].second, x += q.donors[e].second * mesh.point(q.donors[e].first);
    worst_sum = std::max(worst_sum, std::abs(sum - 1)), worst_position = std::max(worst_position, (x - mesh.point(q.receptors[r])).norm());
    wider += q.donor_start[r + 1] - q.donor_start[r] == 9;
  }
  CHECK(worst_sum < 1e-12);
  CHECK(worst_position < 3e-4);
  CHECK(wider > q.receptors.size() / 2);
  // The patch's two outer layers are receptors; background points under the patch are receptors
  // near its edge and holes further in (overlap minimisation: they serve no field point).
  CHECK(o.role[mesh.node(0, 0, 5, 0)] == NodeRole::Receptor);
  CHECK(o.role[mesh.node(0, 1, 5, 0)] == NodeRole::Receptor);
  CHECK(o.role[mesh.node(0, 10, 10, 0)] == NodeRole::Field);
  CHECK(o.role[mesh.node(1, 16, 16, 0)] == NodeRole::Hole);
  CHECK(o.count(NodeRole::Hole) > 0);
  std::size_t holes = 0;
  for (const auto& grid : dci.iblank)
    for (int v : grid) holes += v == kHole;
  CHECK(o.count(NodeRole::Hole) == holes);
  // No field node's equations reach a hole: its faces' nodes and their gradient stencils.
  std::size_t reaching = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k)
    if (o.role[k] == NodeRole::Field)
      for (const auto& n1 : mesh.neighbours(k))
        for (const auto& [m, w] : mesh.gradient_stencil(n1.node)) reaching += o.role[m] == NodeRole::Hole;
  CHECK(reaching == 0);
}

TEST_CASE("overset nodes: a connectivity of other grids, or with orphans, is refused naming them", "[overset][errors]") {
  const Assembly a = square_with_patch(17);
  DomainConnectivity dci = assemble_once(a);
  const DualMesh2d mesh = overset_mesh(a);
  DomainConnectivity renamed = dci;
  renamed.grid_names[0] = "hull";
  CHECK_THROWS_WITH(overset_nodes(mesh, renamed, "run/dci.h5"), Catch::Contains("run/dci.h5") && Catch::Contains("'hull'"));
  DomainConnectivity resized = dci;
  resized.dims[1][0] = 18;
  CHECK_THROWS_WITH(overset_nodes(mesh, resized, "run/dci.h5"), Catch::Contains("18 x 17 x 1"));
  Assembly apart = a;
  for (std::size_t k = 0; k < apart.grids[0].block.point_count(); ++k) apart.grids[0].block.x()[k] += 5;  // no longer overlapping
  apart.accept_orphans = true;
  const DomainConnectivity orphaned = assemble_once(apart);
  REQUIRE(!orphaned.orphans.empty());
  const DualMesh2d mesh_apart = overset_mesh(apart);
  CHECK_THROWS_WITH(overset_nodes(mesh_apart, orphaned, "run/dci.h5"),
                    Catch::Contains("orphan") && Catch::Contains("grid 'patch' point (i, j) = (") && Catch::Contains("Widen the overlap"));
  const OversetNodes kept = overset_nodes(mesh_apart, orphaned, "run/dci.h5", true);
  CHECK(kept.orphans == orphaned.orphans.size());
  // A field point on an overset side has no values to take: refused by the solver, naming it.
  FlowOptions opt;
  IncompressibleFlow2d flow(mesh, sides(BoundaryCondition2d::inlet(Eigen::Vector2d(1, 0))), opt);
  CHECK_THROWS_WITH(flow.set_overset(OversetNodes::all_field(mesh.nodes())),
                    Catch::Contains("overset side patch.imin") && Catch::Contains("block 'patch' grid point (i, j) = (0, "));
}

TEST_CASE("a uniform stream through a static overset assembly stays uniform", "[overset]") {
  const Assembly a = square_with_patch(21);
  const DualMesh2d mesh = overset_mesh(a);
  const Eigen::Vector2d stream(1.0, 0.25);
  std::vector<BoundaryCondition2d> s = sides(BoundaryCondition2d::inlet(stream));
  s[4 + 1] = BoundaryCondition2d::outlet();  // background imax
  FlowOptions o;
  o.reynolds = 50;
  o.time_step = 0.02;
  o.pressure_tolerance = o.momentum_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, s, o);
  flow.set_overset(overset_nodes(mesh, assemble_once(a), "test"));
  for (std::size_t n = 0; n < mesh.nodes(); ++n) flow.u()[n] = stream.x(), flow.v()[n] = stream.y();
  for (int step = 0; step < 20; ++step) flow.step();
  double err = 0, p = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n)
    err = std::max(err, std::hypot(flow.u()[n] - stream.x(), flow.v()[n] - stream.y())), p = std::max(p, std::abs(flow.p()[n]));
  CHECK(err < 1e-10);
  CHECK(p < 1e-9);
  // The quadratic face fluxes: left unset (the run above) they are off on overset grids; asked for
  // there, they are refused, naming the key.
  REQUIRE_FALSE(o.quadratic_face_fluxes.has_value());
  o.quadratic_face_fluxes = true;
  IncompressibleFlow2d quadratic(mesh, s, o);
  CHECK_THROWS_WITH(quadratic.set_overset(overset_nodes(mesh, assemble_once(a), "test")), Catch::Contains("solver.quadratic_face_fluxes"));
}

namespace {

struct Errors {
  double v_max, v_l2, p_max, p_l2;
};

// Observed orders between two grids of ratio 2.
Errors orders(const Errors& coarse, const Errors& fine) {
  return {std::log2(coarse.v_max / fine.v_max), std::log2(coarse.v_l2 / fine.v_l2), std::log2(coarse.p_max / fine.p_max), std::log2(coarse.p_l2 / fine.p_l2)};
}

// The steady manufactured solution of tests/test_flow_2d.cpp, u = sin(pi x) cos(pi y),
// v = -cos(pi x) sin(pi y), p = sin(pi x) sin(pi y) / 2, nu = 0.1, on the square with the patch;
// errors over the field nodes (where the equations are solved), the L2 norm by dual volume.
Errors overset_manufactured_errors(int n) {
  const double pi = M_PI, nu = 0.1;
  auto exact_v = [pi](const Eigen::Vector2d& x) {
    return Eigen::Vector2d(std::sin(pi * x.x()) * std::cos(pi * x.y()), -std::cos(pi * x.x()) * std::sin(pi * x.y()));
  };
  auto exact_p = [pi](const Eigen::Vector2d& x) { return 0.5 * std::sin(pi * x.x()) * std::sin(pi * x.y()); };
  const Assembly a = square_with_patch(n);
  const DualMesh2d mesh = overset_mesh(a);
  FlowOptions o;
  o.reynolds = 1 / nu;
  o.time_step = 0.0125;
  o.pressure_tolerance = o.momentum_tolerance = 1e-11;
  IncompressibleFlow2d flow(mesh, sides(BoundaryCondition2d::inlet(exact_v)), o);
  flow.set_overset(overset_nodes(mesh, assemble_once(a), "test"));
  flow.set_source([pi, nu](const Eigen::Vector2d& x, double) {
    const double sx = std::sin(pi * x.x()), cx = std::cos(pi * x.x()), sy = std::sin(pi * x.y()), cy = std::cos(pi * x.y());
    return Eigen::Vector2d(pi * sx * cx + 0.5 * pi * cx * sy + 2 * pi * pi * nu * sx * cy, pi * sy * cy + 0.5 * pi * sx * cy - 2 * pi * pi * nu * cx * sy);
  });
  for (int s = 0; s < 5000; ++s)
    if (flow.step().velocity_change < 1e-10) break;
  const auto& role = flow.overset().role;
  double offset = 0, volume = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k)
    if (role[k] == NodeRole::Field) offset += (flow.p()[k] - exact_p(mesh.point(k))) * mesh.volume(k), volume += mesh.volume(k);
  offset /= volume;
  Errors e{0, 0, 0, 0};
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    if (role[k] != NodeRole::Field) continue;
    const double dv = (Eigen::Vector2d(flow.u()[k], flow.v()[k]) - exact_v(mesh.point(k))).cwiseAbs().maxCoeff();
    const double dp = std::abs(flow.p()[k] - offset - exact_p(mesh.point(k)));
    e.v_max = std::max(e.v_max, dv), e.p_max = std::max(e.p_max, dp);
    e.v_l2 += dv * dv * mesh.volume(k), e.p_l2 += dp * dp * mesh.volume(k);
  }
  e.v_l2 = std::sqrt(e.v_l2 / volume), e.p_l2 = std::sqrt(e.p_l2 / volume);
  return e;
}

}  // namespace

// A closed domain on overset grids: its continuity rows do not sum to zero (fluxes into receptors
// cross no other field cell), so the remainder is spread as a uniform source
// (balance_closed_overset). With quadratic donors the manufactured solution converges at second
// order, 25 -> 49: velocity max 2.13, L2 2.01, pressure max 1.95, L2 1.98 (fine errors 0.00026,
// 0.00098). With bilinear donors it did not (pressure max 0.0072 -> 0.0042: known defect 6).
// About five minutes: not in CI (scripts/validate.sh does not run it either; unit_tests "[overset_mms]").
TEST_CASE("a manufactured solution in a closed domain across a static overlap", "[.][overset_mms]") {
  const Errors coarse = overset_manufactured_errors(25), fine = overset_manufactured_errors(49);
  const auto [v_max, v_l2, p_max, p_l2] = orders(coarse, fine);
  SUCCEED("orders 25 -> 49 (background; the patch 17 -> 33): velocity max " << v_max << ", L2 " << v_l2 << "; pressure max " << p_max << ", L2 "
                                                                             << p_l2 << " (fine errors " << fine.v_max << ", " << fine.p_max << ")");
  CHECK(v_l2 >= 1.8);
  CHECK(v_max >= 1.8);
  CHECK(p_l2 >= 1.8);
  CHECK(p_max >= 1.7);
}

namespace {

// Plane Poiseuille flow through a channel [0, 3] x [0, 1] with the patch turned across its
// middle: u = 4 y (1 - y), v = 0, p = 8 nu (3 - x), between a parabolic inlet and an outlet at
// p = 0. One grid reproduces it exactly (a quadratic velocity, a linear pressure); across the
// overlap the bilinear interpolation of u is O(h^2), so the errors are the overset coupling's.
Errors overset_poiseuille_errors(int n, DonorOrder order = DonorOrder::Quadratic, double wave = 0.05, int correctors = 2) {
  const double nu = 0.1;
  const Assembly a = background_with_patch(n, 3, {1.5, 0.5}, 0.3, wave);
  const DualMesh2d mesh = overset_mesh(a);
  std::vector<BoundaryCondition2d> s = sides(BoundaryCondition2d::wall());
  s[4] = BoundaryCondition2d::inlet([](const Eigen::Vector2d& x) { return Eigen::Vector2d(4 * x.y() * (1 - x.y()), 0); });
  s[5] = BoundaryCondition2d::outlet();
  FlowOptions o;
  o.reynolds = 1 / nu;
  o.time_step = 0.05;
  o.correctors = correctors;
  o.pressure_tolerance = o.momentum_tolerance = 1e-11;
  IncompressibleFlow2d flow(mesh, s, o);
  flow.set_overset(overset_nodes(mesh, assemble_once(a), "test", false, order));
  double change = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 4000 && !(change < 1e-9); ++step) change = flow.step().velocity_change;
  CHECK(change < 1e-9);  // steady
  const auto& role = flow.overset().role;
  Errors e{0, 0, 0, 0};
  double volume = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    if (role[k] != NodeRole::Field) continue;
    const Eigen::Vector2d x = mesh.point(k);
    const double dv = (Eigen::Vector2d(flow.u()[k], flow.v()[k]) - Eigen::Vector2d(4 * x.y() * (1 - x.y()), 0)).cwiseAbs().maxCoeff();
    const double dp = std::abs(flow.p()[k] - 8 * nu * (3 - x.x()));
    e.v_max = std::max(e.v_max, dv), e.p_max = std::max(e.p_max, dp);
    e.v_l2 += dv * dv * mesh.volume(k), e.p_l2 += dp * dp * mesh.volume(k), volume += mesh.volume(k);
  }
  e.v_l2 = std::sqrt(e.v_l2 / volume), e.p_l2 = std::sqrt(e.p_l2 / volume);
  return e;
}

}  // namespace

// Couette flow through the same channel, u = y: linear, so the bilinear interpolation at the
// receptors is exact, and so must be the overset solution (no pressure, no v).
TEST_CASE("Couette flow across a static overlap is exact", "[overset]") {
  const Assembly a = background_with_patch(21, 3, {1.5, 0.5}, 0.3, 0.0);
  const DualMesh2d mesh = overset_mesh(a);
  std::vector<BoundaryCondition2d> s = sides(BoundaryCondition2d::wall());
  s[4] = BoundaryCondition2d::inlet([](const Eigen::Vector2d& x) { return Eigen::Vector2d(x.y(), 0); });
  s[5] = BoundaryCondition2d::outlet();
  s[7] = BoundaryCondition2d::wall(Eigen::Vector2d(1, 0));
  FlowOptions o;
  o.reynolds = 10;
  o.time_step = 0.05;
  o.pressure_tolerance = o.momentum_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, s, o);
  flow.set_overset(overset_nodes(mesh, assemble_once(a), "test"));
  for (std::size_t k = 0; k < mesh.nodes(); ++k) flow.u()[k] = mesh.point(k).y();
  for (int step = 0; step < 30; ++step) flow.step();
  double dv = 0, dp = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k)
    if (flow.overset().role[k] != NodeRole::Hole)
      dv = std::max({dv, std::abs(flow.u()[k] - mesh.point(k).y()), std::abs(flow.v()[k])}), dp = std::max(dp, std::abs(flow.p()[k]));
  CHECK(dv < 1e-9);
  CHECK(dp < 1e-9);
}

// Measured (docs/flow-solver.md, known defect 6). With the DCI's bilinear donors the pressure
// carries an extra drop across the overlap: the bilinear interpolation of the parabola at the
// receptors is O(h^2) low, an O(1) viscous drag per unit volume on the fringe's field nodes. Its
// largest error is 0.031 -> 0.018 (of a drop of 2.4) from 11 to 21 points across, velocity
// 0.0065 -> 0.0022. Quadratic donors (the default) take these to 0.0051 -> 0.0015 and
// 0.0017 -> 0.0008; what remains converges at about first order in velocity (L2 order 0.95). The
// bounds guard these figures.
TEST_CASE("Poiseuille flow across a static overlap: quadratic donors against bilinear ones", "[overset][mms]") {
  const Errors coarse = overset_poiseuille_errors(11), fine = overset_poiseuille_errors(21);
  const Errors linear = overset_poiseuille_errors(21, DonorOrder::Linear);
  const auto [v_max, v_l2, p_max, p_l2] = orders(coarse, fine);
  SUCCEED("orders 11 -> 21 across: velocity max " << v_max << ", L2 " << v_l2 << "; pressure max " << p_max << ", L2 " << p_l2 << " (errors "
                                                   << coarse.v_max << " -> " << fine.v_max << ", " << coarse.p_max << " -> " << fine.p_max << "; L2 "
                                                   << coarse.v_l2 << " -> " << fine.v_l2 << ", " << coarse.p_l2 << " -> " << fine.p_l2
                                                   << "); bilinear donors on 21: " << linear.v_max << ", " << linear.p_max);
  CHECK(fine.p_max < 0.002);
  CHECK(fine.v_max < 0.001);
  CHECK(fine.p_max < 0.12 * linear.p_max);
  CHECK(fine.v_max < 0.4 * linear.v_max);
  CHECK(p_max >= 1.5);
  CHECK(v_l2 >= 0.9);
}

// Known defect 6: on the next grid (41 across, the patch 33; nu dt / h^2 = 8) the default two
// PISO correctors do not settle: a mode at the outlet's corners keeps |dv/dt| about 1e-4 (before
// the receptors joined the momentum solve, a mode in the fringe kept it at 0.02). Three
// correctors settle in 73 steps; so do two at half the time step (141 steps). The errors go on
// converging: velocity max 0.00076 -> 0.00026, pressure max 0.0015 -> 0.00054 (orders 1.54 and
// 1.45 when last run). Minutes: not in CI.
TEST_CASE("Poiseuille flow across a static overlap, 21 -> 41, three correctors", "[.][overset_fine]") {
  const Errors coarse = overset_poiseuille_errors(21, DonorOrder::Quadratic, 0.05, 3), fine = overset_poiseuille_errors(41, DonorOrder::Quadratic, 0.05, 3);
  const auto [v_max, v_l2, p_max, p_l2] = orders(coarse, fine);
  SUCCEED("orders 21 -> 41: velocity max " << v_max << ", L2 " << v_l2 << "; pressure max " << p_max << ", L2 " << p_l2 << " (errors " << coarse.v_max
                                             << " -> " << fine.v_max << ", " << coarse.p_max << " -> " << fine.p_max << ")");
  CHECK(v_max >= 1.4);
  CHECK(p_max >= 1.4);
}
