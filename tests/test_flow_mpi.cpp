// The flow solver split over MPI ranks gives the one-rank answer: each rank runs the case alone
// (MPI_COMM_SELF) and then together with the others (MPI_COMM_WORLD), on the five-block DFG
// channel at Re = 100 with the cylinder shedding-start transient, whose node split cuts through
// blocks and interfaces, and on a lid-driven warped cube in 3D. Tagged [mpi] and hidden: ctest runs it under mpirun with two ranks
// (tests/CMakeLists.txt); on one rank it compares a run with itself.
#include <catch2/catch.hpp>

#include <cmath>

#include "shared/config_schema.hpp"
#include "shared/error.hpp"
#include "shared/grid_generators/grid_generators.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/flow/wall_forces.hpp"

using namespace towtank;

namespace {

struct Forces {
  Eigen::Vector2d pressure, viscous;
  double moment;
};

std::vector<BoundaryCondition2d> dfg_conditions(const DualMesh2d& mesh) {
  std::vector<BoundaryCondition2d> bc(static_cast<std::size_t>(mesh.patch_count()), BoundaryCondition2d::wall());
  const auto [lo, hi] = mesh.patch_ends(DualMesh2d::patch(1, Side::IMin));  // dfg_left.imin
  bc[static_cast<std::size_t>(DualMesh2d::patch(1, Side::IMin))] = BoundaryCondition2d::inlet([lo = lo, hi = hi](const Eigen::Vector2d& x) {
    const double s = (x - lo).norm() / (hi - lo).norm();
    return Eigen::Vector2d(4 * 1.5 * s * (1 - s), 0);
  });
  bc[static_cast<std::size_t>(DualMesh2d::patch(4, Side::IMax))] = BoundaryCondition2d::outlet();  // dfg_right.imax
  return bc;
}

// Forces on the cylinder (dfg_ogrid.imin) after `steps` steps on the ranks of `comm`.
Forces run(const DualMesh2d& mesh, MPI_Comm comm, int steps) {
  FlowOptions o;
  o.reynolds = 100;
  o.time_step = 0.02;
  o.momentum_tolerance = o.pressure_tolerance = 1e-12;
  IncompressibleFlow2d flow(mesh, dfg_conditions(mesh), o, comm);
  for (int s = 0; s < steps; ++s) flow.step();
  flow.gather_fields();
  std::vector<bool> walls(static_cast<std::size_t>(mesh.patch_count()), false);
  walls[static_cast<std::size_t>(DualMesh2d::patch(0, Side::IMin))] = true;
  const WallForce2d f = wall_force(mesh, flow.u(), flow.v(), flow.p(), o.reynolds, walls, Eigen::Vector2d(2, 2));
  return {f.pressure, f.viscous, f.moment()};
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

TEST_CASE("two ranks give the one-rank wall forces after 100 steps to 1e-9", "[.][mpi]") {
  const config::Section s =
      config::check("kind: dfg_channel\nquarter: 12\nradial: 9\nwall_spacing: 0.03\nwake: 25\n", "test.yaml", generate_section_spec(), ".");
  const DualMesh2d mesh(generate_grid(s, "dfg"));
  const Forces alone = run(mesh, MPI_COMM_SELF, 100);
  const Forces together = run(mesh, MPI_COMM_WORLD, 100);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  INFO("ranks " << ranks << ", nodes " << mesh.nodes() << ": pressure force (" << together.pressure.x() << ", " << together.pressure.y()
                << ") vs (" << alone.pressure.x() << ", " << alone.pressure.y() << "), viscous x " << together.viscous.x() << " vs "
                << alone.viscous.x() << ", moment " << together.moment << " vs " << alone.moment);
  // Force vectors relative to their size: the lift is 1e-4 of the drag here, and its last digits
  // are the linear solvers' (tolerance 1e-12), not the partition's.
  CHECK((together.pressure - alone.pressure).norm() / alone.pressure.norm() < 1e-9);
  CHECK((together.viscous - alone.viscous).norm() / alone.viscous.norm() < 1e-9);
  CHECK(relative(together.moment, alone.moment) < 1e-9);
  CHECK(std::abs(alone.pressure.y()) > 1e-5);  // the lift is not zero: the comparison is not of noise
}

namespace {

// The lid-driven cube on a warped 13^3 grid (the lid jmax moves along x): every field after
// `steps` steps on the ranks of `comm`, gathered.
std::vector<double> cube_run(const DualMesh3d& mesh, MPI_Comm comm, int steps, bool quadratic, bool near_wall_closed) {
  std::vector<BoundaryCondition3d> sides(6, BoundaryCondition3d::wall());
  sides[static_cast<std::size_t>(DualMesh3d::patch(0, Side::JMax))] = BoundaryCondition3d::wall(Eigen::Vector3d(1, 0, 0));
  FlowOptions o;
  o.reynolds = 100;
  o.time_step = 0.05;
  o.momentum_tolerance = o.pressure_tolerance = 1e-12;
  o.quadratic_face_fluxes = quadratic;
  o.near_wall_closed = near_wall_closed;
  IncompressibleFlow3d flow(mesh, sides, o, comm);
  for (int s = 0; s < steps; ++s) flow.step();
  flow.gather_fields();
  std::vector<double> all;
  for (int c = 0; c < 3; ++c) all.insert(all.end(), flow.velocity(c).begin(), flow.velocity(c).end());
  all.insert(all.end(), flow.p().begin(), flow.p().end());
  return all;
}

}  // namespace

// With and without the quadratic face fluxes (their gradients' gradients cross the ranks' halo),
// and with them and the near-wall rows (near_wall_closed), where the edge rows' cubics along the
// grid lines reach three nodes into the cube (edge_rows.cpp).
TEST_CASE("two ranks give the one-rank 3D flow after 30 steps to 1e-9", "[.][mpi]") {
  const int variant = GENERATE(0, 1, 2);
  const bool quadratic = variant > 0, near_wall_closed = variant == 2;
  const int n = 13;
  StructuredBlock b("cube", n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double s = double(i) / (n - 1), t = double(j) / (n - 1), r = double(k) / (n - 1);
        b.set_point(i, j, k, {s + 0.1 * t + 0.05 * std::sin(M_PI * s) * std::sin(M_PI * r), 0.6 * t * t + 0.4 * t, r + 0.05 * std::sin(M_PI * t)});
      }
  const DualMesh3d mesh(b);
  const std::vector<double> alone = cube_run(mesh, MPI_COMM_SELF, 30, quadratic, near_wall_closed),
                            together = cube_run(mesh, MPI_COMM_WORLD, 30, quadratic, near_wall_closed);
  double worst = 0, size = 0;
  for (std::size_t k = 0; k < alone.size(); ++k) worst = std::max(worst, std::abs(together[k] - alone[k])), size = std::max(size, std::abs(alone[k]));
  INFO("quadratic face fluxes " << quadratic << ", near-wall rows " << near_wall_closed << ": largest difference " << worst << " of values up to " << size);
  CHECK(size > 0.5);
  CHECK(worst < 1e-9 * size);
}

TEST_CASE("an inlet function that fails at one rank's nodes stops every rank with its message", "[.][mpi]") {
  const config::Section s =
      config::check("kind: dfg_channel\nquarter: 8\nradial: 7\nwall_spacing: 0.05\nwake: 17\n", "test.yaml", generate_section_spec(), ".");
  const DualMesh2d mesh(generate_grid(s, "dfg"));
  std::vector<BoundaryCondition2d> bc = dfg_conditions(mesh);
  // Not finite in the inlet's upper part after t = 0.05 (as a case-file function can be): only
  // the rank that owns those nodes finds it.
  bc[static_cast<std::size_t>(DualMesh2d::patch(1, Side::IMin))] = BoundaryCondition2d::inlet_in_time([](const Eigen::Vector2d& x, double t) {
    if (t > 0.05 && x.y() > 3) throw InputError("the expression 'sqrt(3 - y)' is nan at (x, y, t) = (0, " + std::to_string(x.y()) + ", " + std::to_string(t) + ")");
    return Eigen::Vector2d(1, 0);
  });
  FlowOptions o;
  o.reynolds = 100;
  o.time_step = 0.02;
  IncompressibleFlow2d flow(mesh, bc, o, MPI_COMM_WORLD);
  flow.step(), flow.step();
  CHECK_THROWS_WITH(flow.step(), Catch::Contains("the expression 'sqrt(3 - y)' is nan at (x, y, t) = (0, "));
}
