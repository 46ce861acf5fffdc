// Moving grids (issue #6, seed paper Eqs. 57-58): a placed mesh is the mesh of the moved blocks
// (DualMesh::place), exactly; bad placements are refused.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "solver/flow/incompressible_flow.hpp"
#include "solver/mesh/dual_mesh.hpp"
#include "test_support.hpp"
#include "solver/overset/overset_case.hpp"
#include "solver/overset/overset_motion.hpp"

using namespace towtank;

namespace {

overset::BackendOptions in_process() {
  overset::BackendOptions o;
  o.kind = "inprocess";
  return o;
}

using test::block_of;

StructuredBlock moved(StructuredBlock b, const RigidTransform& t) {
  for (std::size_t n = 0; n < b.point_count(); ++n) {
    const Eigen::Vector3d x = t.apply(b.point(n));
    b.x()[n] = x.x(), b.y()[n] = x.y(), b.z()[n] = x.z();
  }
  return b;
}

// A curved background and a warped patch over it, two groups (overset: no shared nodes).
std::vector<StructuredBlock> two_grids(int nk) {
  auto z = [nk](int k) { return nk == 1 ? 0.0 : 0.4 * k + 0.03 * k * k; };
  return {block_of("background", 9, 7, nk, [&](int i, int j, int k) { return Eigen::Vector3d(0.5 * i + 0.02 * j * j, 0.4 * j + 0.03 * std::sin(i), z(k)); }),
          block_of("patch", 6, 5, nk, [&](int i, int j, int k) { return Eigen::Vector3d(1 + 0.3 * i + 0.05 * j, 0.8 + 0.25 * j + 0.02 * i * i, z(k) + 0.01 * i); })};
}

template <int D>
void require_same_geometry(const DualMesh<D>& a, const DualMesh<D>& b) {
  const double tol = 1e-12;
  REQUIRE(a.nodes() == b.nodes());
  for (std::size_t n = 0; n < a.nodes(); ++n) {
    REQUIRE((a.point(n) - b.point(n)).norm() < tol);
    REQUIRE(a.volume(n) == Approx(b.volume(n)).epsilon(1e-13));
    REQUIRE(a.neighbours(n).size() == b.neighbours(n).size());
    for (std::size_t m = 0; m < a.neighbours(n).size(); ++m) REQUIRE((a.neighbours(n)[m].offset - b.neighbours(n)[m].offset).norm() < tol);
    const auto sa = a.gradient_stencil(n), sb = b.gradient_stencil(n);
    REQUIRE(sa.size() == sb.size());
    for (std::size_t m = 0; m < sa.size(); ++m) REQUIRE((sa[m].second - sb[m].second).norm() < 1e-10);
    if (a.on_boundary(n)) {
      const auto &wa = a.wall_gradient_stencil(n), &wb = b.wall_gradient_stencil(n);
      REQUIRE(wa.size() == wb.size());
      for (std::size_t m = 0; m < wa.size(); ++m) REQUIRE((wa[m].second - wb[m].second).norm() < 1e-10);
    }
  }
  REQUIRE(a.faces().size() == b.faces().size());
  for (std::size_t f = 0; f < a.faces().size(); ++f) {
    const auto &fa = a.faces()[f], &fb = b.faces()[f];
    REQUIRE((fa.area - fb.area).norm() < tol);
    REQUIRE((fa.midpoint - fb.midpoint).norm() < tol);
    REQUIRE((fa.edge - fb.edge).norm() < tol);
    REQUIRE((fa.moment - fb.moment).norm() < tol);
  }
  REQUIRE(a.boundary_faces().size() == b.boundary_faces().size());
  for (std::size_t e = 0; e < a.boundary_faces().size(); ++e) {
    REQUIRE((a.boundary_faces()[e].area - b.boundary_faces()[e].area).norm() < tol);
    REQUIRE((a.boundary_faces()[e].moment - b.boundary_faces()[e].moment).norm() < tol);
  }
  for (int blk = 0; blk < a.block_count(); ++blk)
    for (std::size_t q = 0; q < a.block_points(blk).size(); ++q) REQUIRE((a.block_points(blk)[q] - b.block_points(blk)[q]).norm() < tol);
}

}  // namespace

TEST_CASE("a placed planar mesh is the mesh of the moved blocks", "[moving]") {
  const auto blocks = two_grids(1);
  const RigidTransform t = RigidTransform::rotation_about(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {1.5, 1.2, 0}) *
                           RigidTransform::translation_by({0.3, -0.2, 0});
  DualMesh2d placed(blocks, {}, {0, 1});
  placed.place({RigidTransform::identity(), t});
  placed.place({RigidTransform::identity(), t});  // from the reference each time: no accumulation
  const DualMesh2d rebuilt({blocks[0], moved(blocks[1], t)}, {}, {0, 1});
  require_same_geometry(placed, rebuilt);
  REQUIRE(placed.placement(1).is_approx(t));
  placed.place({RigidTransform::identity(), RigidTransform::identity()});
  require_same_geometry(placed, DualMesh2d(blocks, {}, {0, 1}));
}

TEST_CASE("a placed mesh in space is the mesh of the moved blocks", "[moving]") {
  const auto blocks = two_grids(4);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d(1, 1, 0).normalized())).toRotationMatrix();
  const RigidTransform t = RigidTransform::rotation_about(r, {1.5, 1.2, 0.5}) * RigidTransform::translation_by({0.1, 0.2, -0.3});
  DualMesh3d placed(blocks, {}, {0, 1});
  placed.place({t, t.inverse()});
  require_same_geometry(placed, DualMesh3d({moved(blocks[0], t), moved(blocks[1], t.inverse())}, {}, {0, 1}));
}

TEST_CASE("placements a mesh cannot take are refused clearly", "[moving]") {
  const auto blocks = two_grids(1);
  DualMesh2d mesh(blocks, {}, {0, 1});
  const RigidTransform tilt = RigidTransform::rotation_about(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix(), {0, 0, 0});
  REQUIRE_THROWS_WITH(mesh.place({RigidTransform::identity(), tilt}), Catch::Contains("'patch'") && Catch::Contains("rotate about z only"));
  REQUIRE_THROWS_WITH(mesh.place({RigidTransform::identity()}), Catch::Contains("1 placements for 2 blocks"));
  // Two blocks joined at an interface move as one.
  const StructuredBlock left = block_of("left", 4, 3, 1, [](int i, int j, int) { return Eigen::Vector3d(i, j, 0); });
  const StructuredBlock right = block_of("right", 4, 3, 1, [](int i, int j, int) { return Eigen::Vector3d(3 + i, j, 0); });
  DualMesh2d joined({left, right});
  REQUIRE_THROWS_WITH(joined.place({RigidTransform::identity(), RigidTransform::translation_by({1, 0, 0})}),
                      Catch::Contains("'left' and 'right' share nodes"));
}

// ---------------------------------------------------------------------------------------------
// Free-stream preservation through a moving, rotating overset assembly.

namespace {

using namespace towtank::connectivity;

// A square patch (n x n points, half-width `half`, turned by 0.5) about `centre` that belongs to
// the object "patch", over a background of bni x bnj points 0.1 apart from the origin; the
// background's points under the patch are holes (overlap minimisation), so moving the patch
// covers and uncovers them.
Assembly patch_over_background(const std::string& background, int n, double half, const Eigen::Vector2d& centre, int bni, int bnj) {
  Assembly a;
  a.source = "patch_over_" + background;
  a.objects = ObjectHierarchy::from_parents({{"patch", ""}});
  AssemblyGrid p;
  p.entry = "patch", p.object = "patch", p.motion = MotionClass::Object;
  p.block = block_of("patch", n, n, 1, [&](int i, int j, int) {
    const double x = half * (-1 + 2.0 * i / (n - 1)), y = half * (-1 + 2.0 * j / (n - 1)), c = std::cos(0.5), s = std::sin(0.5);
    return Eigen::Vector3d(centre.x() + c * x - s * y, centre.y() + s * x + c * y, 0);
  });
  for (int f = 0; f < 4; ++f) p.faces[static_cast<std::size_t>(f)] = FaceKind::Overset;
  AssemblyGrid bg;
  bg.entry = background;
  bg.block = block_of(background, bni, bnj, 1, [](int i, int j, int) { return Eigen::Vector3d(0.1 * i, 0.1 * j, 0); });
  for (int f = 0; f < 4; ++f) bg.faces[static_cast<std::size_t>(f)] = FaceKind::FarField;
  a.grids = {p, bg};
  return a;
}

// [0, 3] x [0, 2] and a patch of half-width 0.5 (21 x 21) at (1.5, 1).
Assembly moving_patch_assembly() { return patch_over_background("background", 21, 0.5, {1.5, 1}, 31, 21); }

// The patch turns about its centre and moves on a curve: angle 0.8 sin(2 t), offset
// (0.2 sin(1.5 t), 0.1 (1 - cos t)).
std::vector<protocol::ObjectPlacement> patch_motion(double t) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.8 * std::sin(2 * t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {{"patch", RigidTransform::translation_by({0.2 * std::sin(1.5 * t), 0.1 * (1 - std::cos(t)), 0}) * RigidTransform::rotation_about(r, {1.5, 1, 0})}};
}

}  // namespace

TEST_CASE("uniform flow through a moving, rotating overset assembly stays uniform", "[moving]") {
  const Assembly a = moving_patch_assembly();
  const auto blocks = overset::assembly_blocks(a);
  DualMesh2d mesh(blocks.blocks, {}, blocks.groups);
  const Eigen::Vector2d u(1.0, 0.25);
  // Patch sides overset; the background's inflow sides (imin, jmin) an inlet, the others an outlet.
  std::vector<BoundaryCondition2d> bc(8, BoundaryCondition2d::overset());
  bc[4] = bc[6] = BoundaryCondition2d::inlet(u);
  bc[5] = bc[7] = BoundaryCondition2d::outlet(0);
  FlowOptions o;
  o.reynolds = 100, o.time_step = 0.02;
  IncompressibleFlow2d flow(mesh, bc, o);
  std::fill(flow.u().begin(), flow.u().end(), u.x());
  std::fill(flow.v().begin(), flow.v().end(), u.y());
  Assembly engine_assembly = a;
  auto backend = overset::make_backend(in_process(), engine_assembly);
  overset::MovingOverset<2> loop(a, blocks.groups, mesh, flow, *backend, patch_motion);
  std::size_t uncovered = 0, covered = 0;
  for (int n = 0; n < 100; ++n) {
    const overset::MovingStep s = loop.step();
    uncovered += s.roles.uncovered, covered += s.roles.covered;
    REQUIRE(s.holes > 10);
  }
  double error = 0, pressure = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    error = std::max(error, (flow.velocity_at(k) - u).norm());
    pressure = std::max(pressure, std::abs(flow.p()[k]));
  }
  INFO("velocity error " << error << ", pressure " << pressure << "; " << uncovered << " points uncovered, " << covered << " covered");
  CHECK(error <= 1e-10);
  CHECK(pressure <= 1e-10);
  // The patch moved over the background: holes were uncovered and covered, and got values.
  CHECK(uncovered > 10);
  CHECK(covered > 10);
  // It is where the motion put it.
  const RigidTransform placed = patch_motion(flow.time())[0].local;
  CHECK((mesh.block_points(0)[0] - placed.apply(a.grids[0].block.point(0)).head<2>()).norm() < 1e-12);
}

// The jump of a field point that becomes a receptor (RoleChanges::new_receptor_jump): with linear
// donors on the patch (squares of side h turned by 0.5), bilinear interpolation reproduces linear
// fields and interpolates c y^2 with the error c (a_y^2 xi (1 - xi) + b_y^2 eta (1 - eta)), a and
// b the cell's sides, (xi, eta) the point's place in it. The patch moves along x, so a field of y
// alone, set before each step, is the same on both grids as they move; the jump is that error's
// largest value over the points that turned receptors, found here from their place in the patch,
// not from the connectivity.
TEST_CASE("the jump of field points that become receptors is the donors' interpolation error", "[moving]") {
  const Assembly a = moving_patch_assembly();
  const auto blocks = overset::assembly_blocks(a);
  DualMesh2d mesh(blocks.blocks, {}, blocks.groups);
  std::vector<BoundaryCondition2d> bc(8, BoundaryCondition2d::overset());
  bc[4] = bc[6] = BoundaryCondition2d::inlet({1, 0});
  bc[5] = bc[7] = BoundaryCondition2d::outlet(0);
  FlowOptions o;
  o.reynolds = 100, o.time_step = 0.02;
  IncompressibleFlow2d flow(mesh, bc, o);
  Assembly engine_assembly = a;
  auto backend = overset::make_backend(in_process(), engine_assembly);
  const auto slide = [](double t) {
    return std::vector<protocol::ObjectPlacement>{{"patch", RigidTransform::translation_by({0.4 * t, 0, 0})}};
  };
  overset::MovingOverset<2> loop(a, blocks.groups, mesh, flow, *backend, slide, DonorOrder::Linear);
  const double h = 1.0 / 20, turn = 0.5, ay = h * std::sin(turn), by = h * std::cos(turn), c = 0.1;
  const auto background = [&](std::size_t k) { return mesh.owner_block(k) == 1; };
  std::size_t new_receptors = 0;
  for (const bool quadratic : {false, true}) {
    INFO((quadratic ? "v = (1 + c (y - 1)^2, 0)" : "v = (1 + c (y - 1), 0)"));
    for (int n = 0; n < 25; ++n) {
      for (std::size_t k = 0; k < mesh.nodes(); ++k) {
        const double y = mesh.point(k).y();
        flow.u()[k] = 1 + c * (quadratic ? (y - 1) * (y - 1) : y - 1);
        flow.v()[k] = 0;
      }
      const std::vector<NodeRole> before = flow.overset().role;
      const overset::MovingStep s = loop.step();
      const Eigen::Vector2d centre(1.5 + 0.4 * flow.time(), 1);
      double expected = 0;
      std::size_t count = 0;
      for (std::size_t k = 0; k < mesh.nodes(); ++k) {
        if (!(before[k] == NodeRole::Field && flow.overset().role[k] == NodeRole::Receptor)) continue;
        ++count;
        REQUIRE(background(k));
        const Eigen::Vector2d d = mesh.point(k) - centre;
        const double along = (std::cos(turn) * d.x() + std::sin(turn) * d.y() + 0.5) / h, across = (-std::sin(turn) * d.x() + std::cos(turn) * d.y() + 0.5) / h;
        const double xi = along - std::floor(along), eta = across - std::floor(across);
        if (quadratic) expected = std::max(expected, c * (ay * ay * xi * (1 - xi) + by * by * eta * (1 - eta)));
      }
      CHECK(s.roles.new_receptors == count);
      CHECK(s.roles.new_receptor_jump == Approx(expected).epsilon(1e-9).margin(1e-13));
      new_receptors += count;
    }
  }
  CHECK(new_receptors > 20);
}

namespace {

// The backend it is given, recording the (step, iteration) of each request.
class RecordingBackend : public overset::ConnectivityBackend {
 public:
  explicit RecordingBackend(Assembly& a) : inner_(overset::make_backend(in_process(), a)) {}
  std::vector<std::pair<std::int64_t, std::int64_t>> requests;

 protected:
  DomainConnectivity fetch(const overset::ConnectivityRequest& r) override {
    requests.emplace_back(r.step, r.iteration);
    return inner_->update(r);
  }

 private:
  std::unique_ptr<overset::ConnectivityBackend> inner_;
};

struct CouetteRun {
  double error = 0, pressure = 0;  // the largest velocity error of the points that are not holes, the largest pressure
  std::vector<double> u, v;         // at the end
  std::vector<std::pair<std::int64_t, std::int64_t>> requests;
  int step_requests = 0;            // as the steps counted them
  double seconds = 0;               // the steps' connectivity waits, summed
};

// Couette flow u = y in a channel [0, 3] x [0, 1] (31 x 11; a wall at rest below, one moving at
// u = 1 above, inlet u = y, outlet) with a patch (half-width 0.3, 13 x 13, turned by 0.5) moving
// over it by `motion` for `duration`; with `again`, motions that change within a step, after
// which the patch must be where `end` (default: `motion`) has it.
CouetteRun couette(const overset::ObjectMotion& motion, double dt, int outer_iterations = 1, const overset::IterationMotion& again = {},
                   double duration = 2, const overset::ObjectMotion& end = {}, MPI_Comm comm = MPI_COMM_SELF) {
  const Assembly a = patch_over_background("channel", 13, 0.3, {1.5, 0.5}, 31, 11);
  const auto blocks = overset::assembly_blocks(a);
  DualMesh2d mesh(blocks.blocks, {}, blocks.groups);
  std::vector<BoundaryCondition2d> bc(8, BoundaryCondition2d::overset());
  bc[4] = BoundaryCondition2d::inlet([](const Eigen::Vector2d& x) { return Eigen::Vector2d(x.y(), 0); });
  bc[5] = BoundaryCondition2d::outlet(0);
  bc[6] = BoundaryCondition2d::wall();
  bc[7] = BoundaryCondition2d::wall(Eigen::Vector2d(1, 0));
  FlowOptions o;
  o.reynolds = 10, o.time_step = dt, o.outer_iterations = outer_iterations;
  o.pressure_tolerance = o.momentum_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, bc, o, comm);
  for (std::size_t k = 0; k < mesh.nodes(); ++k) flow.u()[k] = mesh.point(k).y();
  Assembly engine_assembly = a;
  RecordingBackend backend(engine_assembly);
  overset::MovingOverset<2> loop(a, blocks.groups, mesh, flow, backend, motion);
  loop.set_iteration_motion(again);
  CouetteRun run;
  for (int n = 0; n < static_cast<int>(std::lround(duration / dt)); ++n) {
    const overset::MovingStep s = loop.step();
    run.step_requests += s.requests;
    run.seconds += s.connectivity_seconds;
  }
  flow.gather_fields();
  for (std::size_t k = 0; k < mesh.nodes(); ++k)
    if (flow.overset().role[k] != NodeRole::Hole) {
      run.error = std::max(run.error, (flow.velocity_at(k) - Eigen::Vector2d(mesh.point(k).y(), 0)).norm());
      run.pressure = std::max(run.pressure, std::abs(flow.p()[k]));
    }
  run.u = flow.u(), run.v = flow.v();
  run.requests = backend.requests;
  const RigidTransform placed = (end ? end : motion)(flow.time())[0].local;
  REQUIRE((mesh.block_points(0)[0] - placed.apply(a.grids[0].block.point(0)).head<2>()).norm() < 1e-12);
  return run;
}

std::pair<double, double> couette_errors(const overset::ObjectMotion& motion, double dt) {
  const CouetteRun r = couette(motion, dt);
  return {r.error, r.pressure};
}

}  // namespace

// A translating patch: the field is linear, so interpolation and the spatial terms are exact, and
// a patch point's velocity changes only because it moves: BDF2 of u along its path is the grid
// velocity's y-component by Eq. (57). Only the relative convecting flux F - G gives that (with G
// left out the error is 7e-3), and only receptors that keep their values from where they were
// at the step's start (interpolating the moved donors' old values at the new weights: an error
// of order dt, 3e-4 here).
TEST_CASE("Couette flow seen by a translating patch stays exact", "[moving]") {
  auto motion = [](double t) {
    return std::vector<protocol::ObjectPlacement>{{"patch", RigidTransform::translation_by({0.3 * std::sin(2 * t), 0.05 * std::sin(3 * t), 0})}};
  };
  const auto [error, pressure] = couette_errors(motion, 0.02);
  INFO("largest velocity error " << error << ", pressure " << pressure);
  CHECK(error <= 1e-10);
  CHECK(pressure <= 1e-10);
}

// A turning patch: its grid velocity is the rigid part of Eq. (57) (grid_velocity.hpp), O(dt^2)
// from it, so the error is of second order in time.
TEST_CASE("Couette flow seen by a turning patch: second order in time", "[moving]") {
  auto motion = [](double t) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.6 * std::sin(2 * t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return std::vector<protocol::ObjectPlacement>{
        {"patch", RigidTransform::translation_by({0.2 * std::sin(2 * t), 0.03 * std::sin(3 * t), 0}) * RigidTransform::rotation_about(r, {1.5, 0.5, 0})}};
  };
  const auto coarse = couette_errors(motion, 0.04), fine = couette_errors(motion, 0.02);
  INFO("largest velocity errors " << coarse.first << " (dt 0.04), " << fine.first << " (dt 0.02)");
  CHECK(std::log2(coarse.first / fine.first) >= 1.8);
}

// The same in space: a box patch (9^3 points, half-width 0.35, turned) over a background box
// (15 x 11 x 11) turns about a tilted axis and moves; 30 steps. The dual faces are made of
// non-planar quadrilaterals (triangulated), whose exact first moments keep sum_f G_f = 0.
TEST_CASE("uniform flow through a moving, turning assembly in space stays uniform", "[moving]") {
  Assembly a;
  a.source = "moving_patch_3d";
  a.objects = ObjectHierarchy::from_parents({{"patch", ""}});
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  AssemblyGrid p;
  p.entry = "patch", p.object = "patch", p.motion = MotionClass::Object;
  p.block = block_of("patch", 9, 9, 9, [&](int i, int j, int k) {
    const Eigen::Vector3d x(0.35 * (-1 + i / 4.0), 0.35 * (-1 + j / 4.0), 0.35 * (-1 + k / 4.0));
    return Eigen::Vector3d(Eigen::Vector3d(1.4, 1, 1) + turn * x);
  });
  for (std::size_t f = 0; f < 6; ++f) p.faces[f] = FaceKind::Overset;
  AssemblyGrid bg;
  bg.entry = "background";
  bg.block = block_of("background", 15, 11, 11, [](int i, int j, int k) { return Eigen::Vector3d(0.2 * i, 0.2 * j, 0.2 * k); });
  for (std::size_t f = 0; f < 6; ++f) bg.faces[f] = FaceKind::FarField;
  a.grids = {p, bg};
  const auto blocks = overset::assembly_blocks(a);
  DualMesh3d mesh(blocks.blocks, {}, blocks.groups);
  const Eigen::Vector3d u(1.0, 0.25, -0.2);
  std::vector<BoundaryCondition3d> bc(12, BoundaryCondition3d::overset());
  bc[6] = bc[8] = bc[11] = BoundaryCondition3d::inlet(u);  // imin, jmin, kmax: the stream enters
  bc[7] = bc[9] = bc[10] = BoundaryCondition3d::outlet(0);
  FlowOptions o;
  o.reynolds = 100, o.time_step = 0.02;
  IncompressibleFlow3d flow(mesh, bc, o);
  for (int c = 0; c < 3; ++c) std::fill(flow.velocity(c).begin(), flow.velocity(c).end(), u[c]);
  Assembly engine_assembly = a;
  auto backend = overset::make_backend(in_process(), engine_assembly);
  auto motion = [](double t) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7 * std::sin(2 * t), Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
    return std::vector<protocol::ObjectPlacement>{
        {"patch", RigidTransform::translation_by({0.15 * std::sin(1.5 * t), 0.05 * (1 - std::cos(t)), 0.05 * std::sin(t)}) *
                      RigidTransform::rotation_about(r, {1.4, 1, 1})}};
  };
  overset::MovingOverset<3> loop(a, blocks.groups, mesh, flow, *backend, motion);
  std::size_t holes = 0;
  for (int n = 0; n < 30; ++n) holes = std::max(holes, loop.step().holes);
  double error = 0, pressure = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) {
    error = std::max(error, (flow.velocity_at(k) - u).norm());
    pressure = std::max(pressure, std::abs(flow.p()[k]));
  }
  INFO("velocity error " << error << ", pressure " << pressure << ", holes " << holes);
  CHECK(holes > 0);
  CHECK(error <= 1e-10);
  CHECK(pressure <= 1e-10);
}

// A hybrid grid follows only its chosen degrees of freedom: a refinement box that follows the
// surge of the object whose patch surges, sways and yaws moves along x only, and uniform flow
// through the three grids (patch in refinement box in background) stays uniform.
TEST_CASE("a hybrid grid follows only its degrees of freedom and the flow through it stays uniform", "[moving]") {
  Assembly a;
  a.source = "hybrid_refinement";
  a.objects = ObjectHierarchy::from_parents({{"body", ""}});
  a.reference_points["body"] = Eigen::Vector3d(1.8, 1, 0);
  AssemblyGrid p;
  p.entry = "patch", p.object = "body", p.motion = MotionClass::Object;
  p.block = block_of("patch", 13, 13, 1, [](int i, int j, int) {
    const double x = 0.25 * (-1 + i / 6.0), y = 0.25 * (-1 + j / 6.0), c = std::cos(0.5), s = std::sin(0.5);
    return Eigen::Vector3d(1.8 + c * x - s * y, 1 + s * x + c * y, 0);
  });
  AssemblyGrid r;
  r.entry = "refinement", r.object = "body", r.motion = MotionClass::Hybrid;
  r.follows = {true, false, false, false, false, false};  // surge only
  r.block = block_of("refinement", 33, 25, 1, [](int i, int j, int) { return Eigen::Vector3d(1.0 + 0.05 * i, 0.4 + 0.05 * j, 0); });
  AssemblyGrid bg;
  bg.entry = "background";
  bg.block = block_of("background", 41, 21, 1, [](int i, int j, int) { return Eigen::Vector3d(0.1 * i, 0.1 * j, 0); });
  for (int f = 0; f < 4; ++f) {
    p.faces[static_cast<std::size_t>(f)] = r.faces[static_cast<std::size_t>(f)] = FaceKind::Overset;
    bg.faces[static_cast<std::size_t>(f)] = FaceKind::FarField;
  }
  a.grids = {p, r, bg};
  const auto blocks = overset::assembly_blocks(a);
  DualMesh2d mesh(blocks.blocks, {}, blocks.groups);
  const Eigen::Vector2d u(1.0, -0.3);
  std::vector<BoundaryCondition2d> bc(12, BoundaryCondition2d::overset());
  bc[8] = bc[11] = BoundaryCondition2d::inlet(u);  // background imin, jmax
  bc[9] = bc[10] = BoundaryCondition2d::outlet(0);
  FlowOptions o;
  o.reynolds = 100, o.time_step = 0.02;
  IncompressibleFlow2d flow(mesh, bc, o);
  std::fill(flow.u().begin(), flow.u().end(), u.x());
  std::fill(flow.v().begin(), flow.v().end(), u.y());
  Assembly engine_assembly = a;
  auto backend = overset::make_backend(in_process(), engine_assembly);
  auto surge = [](double t) { return 0.3 * std::sin(t); };
  auto motion = [&](double t) {
    const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.5 * std::sin(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return std::vector<protocol::ObjectPlacement>{
        {"body", RigidTransform::translation_by({surge(t), 0.1 * std::sin(2 * t), 0}) * RigidTransform::rotation_about(yaw, {1.8, 1, 0})}};
  };
  overset::MovingOverset<2> loop(a, blocks.groups, mesh, flow, *backend, motion);
  for (int n = 0; n < 50; ++n) loop.step();
  const RigidTransform& placed = mesh.placement(1);
  CHECK((placed.translation - Eigen::Vector3d(surge(flow.time()), 0, 0)).norm() < 1e-12);
  CHECK(placed.rotation.isIdentity(1e-12));
  CHECK((mesh.placement(0).translation - motion(flow.time())[0].local.translation).norm() < 1e-12);
  double error = 0;
  for (std::size_t k = 0; k < mesh.nodes(); ++k) error = std::max(error, (flow.velocity_at(k) - u).norm());
  INFO("velocity error " << error);
  CHECK(error <= 1e-10);
}

// ---------------------------------------------------------------------------------------------
// Motions that change within a step (predicted from forces, the 6DOF issue; seed paper Figure 4):
// the loop asks them before each outer iteration after the first and requests the connectivity
// again when they move.

namespace {

std::vector<protocol::ObjectPlacement> translating(double t) {
  return {{"patch", RigidTransform::translation_by({0.3 * std::sin(2 * t), 0.05 * std::sin(3 * t), 0})}};
}

double largest_difference(const CouetteRun& a, const CouetteRun& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.u.size(); ++k) d = std::max({d, std::abs(a.u[k] - b.u[k]), std::abs(a.v[k] - b.v[k])});
  return d;
}

}  // namespace

// A predictor one step behind (the placement at t - dt, as a force-driven motion's first guess can
// be) corrected at the second outer iteration to the exact placement and left there: two
// requests a step, numbered (step, 0) and (step, 1); the patch ends where the motion has it, and
// the outer iterations converge to the exact Couette flow (on exact placements from the start it
// is exact to 2e-14): measured 3.1e-6, 5.8e-8 after one step of 3, 5 iterations, 7.6e-12 after
// five steps of 10.
TEST_CASE("a motion that changes within a step gets a connectivity request at the iteration it moves", "[moving]") {
  const double dt = 0.02;
  auto behind = [dt](double t) { return translating(t > 0 ? t - dt : t); };  // the start (t = 0, -dt) as it is
  auto corrected = [](double t, int iteration) -> std::optional<std::vector<protocol::ObjectPlacement>> {
    if (iteration == 1) return translating(t);
    return std::nullopt;
  };
  const CouetteRun r = couette(behind, dt, 10, corrected, 0.1, translating);
  std::vector<std::pair<std::int64_t, std::int64_t>> expected{{0, 0}};
  for (std::int64_t n = 1; n <= 5; ++n) expected.insert(expected.end(), {{n, 0}, {n, 1}});
  CHECK(r.requests == expected);
  CHECK(r.step_requests == 10);
  CHECK(r.seconds > 0);
  const double three = couette(behind, dt, 3, corrected, dt, translating).error, five = couette(behind, dt, 5, corrected, dt, translating).error;
  INFO("velocity error after 5 steps of 10 iterations " << r.error << "; after one step of 3 and 5 iterations " << three << ", " << five);
  CHECK(r.error <= 1e-10);
  CHECK(five <= three / 20);
}

// Moving the grids again, mid-step, to where they already are changes nothing (measured: 0): the new
// connectivity, grid velocities and matrices are those of the step's start, and the iterate,
// its history and the face fluxes go on untouched.
TEST_CASE("moving the grids again within a step to the same placement changes nothing", "[moving]") {
  const double dt = 0.02;
  auto same = [](double t, int) -> std::optional<std::vector<protocol::ObjectPlacement>> { return translating(t); };
  const CouetteRun again = couette(translating, dt, 3, same, 0.4), once = couette(translating, dt, 3, {}, 0.4);
  CHECK(again.requests.size() == 1 + 20 * 3);
  CHECK(once.requests.size() == 1 + 20);
  const double diff = largest_difference(again, once);
  INFO("largest difference " << diff);
  CHECK(diff <= 1e-14);
}

// In parallel the whole state is gathered around a mid-step move (a new connectivity brings a new
// halo): two ranks give the one-rank flow. Hidden: ctest runs [mpi] under mpirun with two ranks.
TEST_CASE("two ranks give the one-rank flow when the grids move within steps", "[.][mpi]") {
  const double dt = 0.02;
  auto behind = [dt](double t) { return translating(t > 0 ? t - dt : t); };
  auto exact = [](double t, int) -> std::optional<std::vector<protocol::ObjectPlacement>> { return translating(t); };
  const CouetteRun alone = couette(behind, dt, 3, exact, 0.1, translating, MPI_COMM_SELF);
  const CouetteRun together = couette(behind, dt, 3, exact, 0.1, translating, MPI_COMM_WORLD);
  REQUIRE(alone.requests == together.requests);
  const double diff = largest_difference(alone, together);
  INFO("largest difference " << diff << " (velocities of order 1; error of the flow " << alone.error << ")");
  CHECK(diff <= 1e-9);
}
