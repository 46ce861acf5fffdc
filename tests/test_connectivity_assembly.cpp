// The connectivity engine on whole assemblies: the shipped assemblies of cases/ reproduce linear
// functions at every receptor, pass an independent geometric check, give the same answer moved
// as pre-transformed; interpolation is second order; free-surface conformation reproduces the
// hydrostatic pressure; bad input is reported.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "shared/grid_generators/grid_generators.hpp"
#include "suggar_like/assembly_file.hpp"
#include "suggar_like/assembly_report.hpp"
#include "suggar_like/connectivity_engine.hpp"
#include "suggar_like/free_surface_conformation.hpp"
#include "suggar_like/sphere_in_box.hpp"

using namespace towtank;
using namespace towtank::connectivity;

namespace {

const std::vector<std::string>& shipped() {
  static const std::vector<std::string> c = {"overset_cylinder_2d", "overset_two_bodies_2d", "overset_child_parent_2d",
                                             "overset_sphere", "sphere_buoyancy"};
  return c;
}

std::string case_file(const std::string& name) { return std::string(TOWTANK_SOURCE_DIR) + "/cases/" + name + "/assembly.yaml"; }

Eigen::Vector3d world(const Assembly& a, const DomainConnectivity& d, int g, const IJK& p) {
  return d.transforms[std::size_t(g)].apply(a.grids[std::size_t(g)].block.point(p.i, p.j, p.k));
}

template <class F>
double interpolate(const Assembly& a, const DomainConnectivity& d, const Receptor& r, F f, const CellWeights& w) {
  double v = 0;
  for (int c = 0; c < 8; ++c)
    if (w[c] != 0) v += w[c] * f(world(a, d, r.donor_grid, {r.donor.i + (c & 1), r.donor.j + ((c >> 1) & 1), r.donor.k + (c >> 2)}));
  return v;
}

// The largest error of a linear function at the receptors, relative to the size of its terms.
double worst_linear_error(const Assembly& a, const DomainConnectivity& d) {
  const auto f = [](const Eigen::Vector3d& x) { return 1.3 + 0.7 * x[0] - 2.1 * x[1] + 0.4 * x[2]; };
  double worst = 0;
  for (const Receptor& r : d.receptors) {
    const Eigen::Vector3d x = world(a, d, r.grid, r.ijk);
    const double scale = 1.3 + 0.7 * std::abs(x[0]) + 2.1 * std::abs(x[1]) + 0.4 * std::abs(x[2]);
    worst = std::max(worst, std::abs(interpolate(a, d, r, f, r.weights) - f(x)) / scale);
  }
  return worst;
}

// A further motion of every object: in the plane for planar assemblies.
void move_objects(Assembly& a, double amount) {
  const bool planar = a.grids.front().block.is_planar();
  int n = 0;
  for (const std::string& o : a.objects.names()) {
    ++n;
    const double deg = M_PI / 180 * amount * 7 * n;
    const Eigen::Vector3d shift(0.03 * amount * n, -0.02 * amount, planar ? 0 : 0.025 * amount);
    const EulerAngles turn{planar ? 0 : 0.5 * deg, planar ? 0 : -0.3 * deg, deg};
    a.objects.set_local(o, body_placement(shift, turn, a.reference_points[o]) * a.objects.local(o));
  }
}

int status_at(const DomainConnectivity& d, int g, int i, int j, int k) {
  const auto& n = d.dims[std::size_t(g)];
  return d.iblank[std::size_t(g)][std::size_t(i + n[0] * (j + n[1] * k))];
}

// The stencil of the solver, written out independently of the engine: the 3x3x3 box and +-2 along
// each axis; across an O-grid seam j wraps (j = nj - 1 is j = 0).
std::vector<std::array<int, 3>> stencil(bool planar) {
  std::vector<std::array<int, 3>> s;
  const int kr = planar ? 0 : 1;
  for (int dk = -kr; dk <= kr; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (di || dj || dk) s.push_back({di, dj, dk});
  for (int a = 0; a < (planar ? 2 : 3); ++a)
    for (int sgn : {-2, 2}) {
      std::array<int, 3> o{0, 0, 0};
      o[a] = sgn;
      s.push_back(o);
    }
  return s;
}

struct Body {
  Eigen::Vector3d centre;
  double radius;
};

// No field point inside a body; every hole inside a body or covered by a cell of another grid with
// no hole corner; no field point's stencil reaches a hole; no donor cell has a hole corner.
void geometric_check(const Assembly& a, const ConnectivityEngine& e, const DomainConnectivity& d, const std::vector<Body>& bodies,
                     double band) {
  std::size_t bad_field = 0, bad_hole = 0, bad_stencil = 0, bad_donor = 0;
  for (std::size_t g = 0; g < a.grids.size(); ++g) {
    const StructuredBlock& b = a.grids[g].block;
    const bool periodic = a.grids[g].periodic_j();
    const auto st = stencil(b.is_planar());
    for (int k = 0; k < b.nk(); ++k)
      for (int j = 0; j < b.nj(); ++j)
        for (int i = 0; i < b.ni(); ++i) {
          const int s = status_at(d, int(g), i, j, k);
          const Eigen::Vector3d x = world(a, d, int(g), {i, j, k});
          bool in_body = false, near_body = false;
          for (const Body& body : bodies) {
            const double r = b.is_planar() ? (x - body.centre).head<2>().norm() : (x - body.centre).norm();
            in_body = in_body || r < body.radius - band;
            near_body = near_body || r < body.radius + band;
          }
          if (s == kField) {
            bad_field += in_body;
            for (const auto& o : st) {
              int ii = i + o[0], jj = j + o[1], kk = k + o[2];
              if (periodic) jj = ((jj % (b.nj() - 1)) + (b.nj() - 1)) % (b.nj() - 1);
              if (ii < 0 || jj < 0 || kk < 0 || ii >= b.ni() || jj >= b.nj() || kk >= b.nk()) continue;
              bad_stencil += status_at(d, int(g), ii, jj, kk) == kHole;
            }
          }
          if (s == kHole && !near_body) {
            bool covered = false;
            for (std::size_t h = 0; h < a.grids.size() && !covered; ++h) {
              if (h == g) continue;
              // With the engine's slack across physical faces: a hole on a concave boundary lies
              // outside the other grids' chords of it.
              const auto hit = e.locator(h).locate(d.transforms[h].inverse().apply(x), nullptr, nullptr, nullptr, 0.25);
              if (!hit) continue;
              bool clean = true;
              for (int c = 0; c < (b.is_planar() ? 4 : 8); ++c)
                clean = clean && status_at(d, int(h), hit->cell.i + (c & 1), hit->cell.j + ((c >> 1) & 1), hit->cell.k + (c >> 2)) != kHole;
              covered = clean;
            }
            bad_hole += !covered;
          }
        }
  }
  for (const Receptor& r : d.receptors)
    for (int c = 0; c < (a.grids.front().block.is_planar() ? 4 : 8); ++c)
      bad_donor += status_at(d, r.donor_grid, r.donor.i + (c & 1), r.donor.j + ((c >> 1) & 1), r.donor.k + (c >> 2)) == kHole;
  CHECK(bad_field == 0);
  CHECK(bad_hole == 0);
  CHECK(bad_stencil == 0);
  CHECK(bad_donor == 0);
}

std::vector<Body> bodies_of(const std::string& name, const Assembly& a) {
  auto at = [&](const std::string& o, Eigen::Vector3d c) { return a.objects.world(o).apply(c); };
  if (name == "overset_cylinder_2d") return {{at("cylinder", {0, 0, 0}), 0.5}};
  if (name == "overset_two_bodies_2d") return {{at("left", {-0.8, 0, 0}), 0.5}, {at("right", {0.8, 0, 0}), 0.5}};
  if (name == "overset_child_parent_2d") return {{at("hull", {0, 0, 0}), 0.6}, {at("flap", {1.2, 0, 0}), 0.15}};
  return {{at("sphere", {0, 0, 0}), 0.5}};
}

}  // namespace

TEST_CASE("every shipped assembly interpolates linear functions exactly, unmoved and moved", "[connectivity]") {
  for (const std::string& name : shipped()) {
    INFO(name);
    Assembly a = load_assembly(case_file(name));
    ConnectivityEngine engine(a);
    const DomainConnectivity d0 = engine.assemble(grid_transforms(a));
    CHECK(d0.orphans.empty());
    CHECK(d0.receptors.size() > 100);
    CHECK(worst_linear_error(a, d0) < 1e-12);
    geometric_check(a, engine, d0, bodies_of(name, a), 0.02);
    move_objects(a, 1.0);
    const DomainConnectivity d1 = engine.assemble(grid_transforms(a), 1);  // re-assembly from the last donors
    CHECK(d1.orphans.empty());
    CHECK(worst_linear_error(a, d1) < 1e-12);
    geometric_check(a, engine, d1, bodies_of(name, a), 0.02);
    // The incremental re-assembly decides as a first assembly of the moved state does.
    ConnectivityEngine fresh(a);
    const DomainConnectivity d2 = fresh.assemble(grid_transforms(a), 1);
    CHECK(d2.iblank == d1.iblank);
    CHECK(d2.receptors.size() == d1.receptors.size());
  }
}

// Known defect 10 (docs/flow-solver.md): a receptor whose donor cell has receptor corners (a
// chain) makes a moving grid's force noisy. Points that overlap minimisation made receptors go
// back to field points where they would be the donors of a receptor at most kFreedDonorRatio
// finer, so on these assemblies, each of which had such chains before (36, 101, 106 and 106 of the
// O-grid's 258 receptors), no receptor has one, unmoved or moved along a path. The near boxes'
// receptors whose donors are the far box's 25 and 39 times larger cells keep theirs (342 and
// 492): there the freed points would compute inside a much finer grid. (Chains through receptors
// around a cut hole remain too: two bodies whose grids each the other cuts, overset_two_bodies_2d.)
TEST_CASE("no receptor takes its value from points that overlap minimisation made receptors on a grid up to kFreedDonorRatio coarser", "[connectivity]") {
  for (const std::string name : {"overset_cylinder_2d", "cylinder_overset", "oscillating_cylinder", "translating_cylinder"}) {
    Assembly a = load_assembly(case_file(name));
    ConnectivityEngine engine(a);
    const bool has_far_box = name == "oscillating_cylinder" || name == "translating_cylinder";
    for (int move = 0; move < 4; ++move) {
      INFO(name << ", after " << move << " further motions");
      if (move > 0) move_objects(a, 0.37 * move);
      const DomainConnectivity d = engine.assemble(grid_transforms(a), move);
      CHECK(d.orphans.empty());
      std::size_t chained_near = 0, chained_coarse = 0;
      for (const Receptor& r : d.receptors) {
        bool chained = false;
        weight_on_receptors(d, r, chained);
        if (!chained) continue;
        ++(r.size_ratio <= kFreedDonorRatio ? chained_near : chained_coarse);
      }
      CHECK(chained_near == 0);
      CHECK((chained_coarse > 0) == has_far_box);
    }
  }
}

TEST_CASE("assembling moved objects equals assembling their pre-transformed grids", "[connectivity]") {
  for (const std::string& name : {std::string("overset_child_parent_2d"), std::string("overset_sphere")}) {
    INFO(name);
    Assembly moved = load_assembly(case_file(name));
    move_objects(moved, 1.5);
    const auto t = grid_transforms(moved);
    Assembly placed = load_assembly(case_file(name));
    for (std::size_t g = 0; g < placed.grids.size(); ++g) {
      StructuredBlock& b = placed.grids[g].block;
      for (std::size_t n = 0; n < b.point_count(); ++n) {
        const Eigen::Vector3d x = t[g].apply(b.point(n));
        b.x()[n] = x[0];
        b.y()[n] = x[1];
        b.z()[n] = x[2];
      }
    }
    for (const std::string& o : placed.objects.names()) placed.objects.set_local(o, RigidTransform::identity());
    const DomainConnectivity dm = assemble_once(moved), dp = assemble_once(placed);
    REQUIRE(dm.iblank == dp.iblank);
    REQUIRE(dm.receptors.size() == dp.receptors.size());
    double worst = 0;
    std::size_t same_cell = 0;
    for (std::size_t r = 0; r < dm.receptors.size(); ++r) {
      const Receptor &p = dm.receptors[r], &q = dp.receptors[r];
      REQUIRE(p.ijk == q.ijk);
      REQUIRE(p.donor_grid == q.donor_grid);
      if (!(p.donor == q.donor)) continue;  // a receptor on a cell face may take either neighbour
      ++same_cell;
      for (int c = 0; c < 8; ++c) worst = std::max(worst, std::abs(p.weights[c] - q.weights[c]));
    }
    CHECK(same_cell > dm.receptors.size() * 99 / 100);
    CHECK(worst < 1e-12);
  }
}

namespace {

Assembly cylinder_in_box(int scale) {
  auto make = [](const std::string& text, const std::string& name) {
    return generate_grid(config::check_node(YAML::Load(text), "test", generate_section_spec(), "."), name).front();
  };
  Assembly a;
  a.source = "cylinder_in_box";
  a.objects = ObjectHierarchy::from_parents({{"cylinder", ""}});
  AssemblyGrid c;
  c.entry = "cylinder";
  c.object = "cylinder";
  c.motion = MotionClass::Object;
  c.faces[IMin] = FaceKind::Wall;
  c.faces[IMax] = FaceKind::Overset;
  c.faces[JMin] = c.faces[JMax] = FaceKind::Seam;
  c.block = make("{kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.5, nk: 1, wall_spacing: 0, ni: " + std::to_string(8 * scale + 1) +
                     ", nj: " + std::to_string(32 * scale + 1) + "}",
                 "cylinder");
  AssemblyGrid bg;
  bg.entry = "background";
  bg.block = make("{kind: box, x_min: -3, x_max: 3, y_min: -3, y_max: 3, nk: 1, ni: " + std::to_string(24 * scale + 1) +
                      ", nj: " + std::to_string(24 * scale + 1) + "}",
                  "background");
  a.grids = {c, bg};
  return a;
}

double worst_smooth_error(const Assembly& a, const DomainConnectivity& d) {
  const auto f = [](const Eigen::Vector3d& x) { return std::sin(2 * x[0]) * std::cos(1.5 * x[1]); };
  double worst = 0;
  for (const Receptor& r : d.receptors) worst = std::max(worst, std::abs(interpolate(a, d, r, f, r.weights) - f(world(a, d, r.grid, r.ijk))));
  return worst;
}

}  // namespace

TEST_CASE("interpolation of a smooth function converges at second order", "[connectivity]") {
  std::vector<double> err;
  for (int scale : {2, 4, 8}) {
    const Assembly a = cylinder_in_box(scale);
    const DomainConnectivity d = assemble_once(a);
    REQUIRE(d.orphans.empty());
    err.push_back(worst_smooth_error(a, d));
  }
  const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  INFO("max errors " << err[0] << " " << err[1] << " " << err[2] << ", orders " << order1 << " " << order2);
  CHECK(order2 > 1.8);
  CHECK(order1 > 1.6);
}

TEST_CASE("free-surface conformation reproduces the hydrostatic pressure at receptors that straddle the interface", "[connectivity]") {
  Assembly a = load_assembly(case_file("overset_sphere"));
  move_objects(a, 1.0);
  DomainConnectivity d = assemble_once(a);
  // An inclined interface z = 0.1 x + 0.05, water below (phi > 0), p = z / Fr^2 in water and at
  // the interface points (the pressure is measured from the calm surface).
  const double Fr2 = 0.25;
  const auto phi_of = [](const Eigen::Vector3d& x) { return 0.1 * x[0] + 0.05 - x[2]; };
  std::vector<std::vector<double>> phi(a.grids.size());
  for (std::size_t g = 0; g < a.grids.size(); ++g)
    for (std::size_t n = 0; n < a.grids[g].block.point_count(); ++n) phi[g].push_back(phi_of(d.transforms[g].apply(a.grids[g].block.point(n))));
  const ConformationStats s = conform_free_surface(a, d, phi);
  REQUIRE(d.pressure);
  CHECK(s.conformed > 50);
  CHECK(s.not_conformable == 0);
  double worst = 0;
  std::size_t straddling = 0;
  for (std::size_t r = 0; r < d.receptors.size(); ++r) {
    const Receptor& rc = d.receptors[r];
    const Eigen::Vector3d x = world(a, d, rc.grid, rc.ijk);
    if (d.pressure->conformed[r]) {
      ++straddling;
      const double p = interpolate(a, d, rc, [&](const Eigen::Vector3d& y) { return y[2] / Fr2; }, d.pressure->weights[r]) +
                       d.pressure->interface_z[r] / Fr2;
      worst = std::max(worst, std::abs(p - x[2] / Fr2));
    } else {
      CHECK(d.pressure->weights[r] == rc.weights);
      CHECK(d.pressure->interface_z[r] == 0);
    }
  }
  CHECK(straddling == s.conformed);
  CHECK(worst < 1e-12);
}

TEST_CASE("the DCI file keeps everything the engine wrote", "[connectivity]") {
  const Assembly a = load_assembly(case_file("overset_two_bodies_2d"));
  DomainConnectivity d = assemble_once(a);
  d.step = 12;
  d.iteration = 3;
  const auto file = std::filesystem::temp_directory_path() / ("dci_roundtrip_" + std::to_string(::getpid()) + ".h5");
  write_dci(file, d);
  const DomainConnectivity r = read_dci(file);
  std::filesystem::remove(file);
  CHECK(r.step == 12);
  CHECK(r.iteration == 3);
  CHECK(r.grid_names == d.grid_names);
  CHECK(r.dims == d.dims);
  CHECK(r.iblank == d.iblank);
  REQUIRE(r.receptors.size() == d.receptors.size());
  for (std::size_t n = 0; n < r.receptors.size(); ++n) {
    CHECK(r.receptors[n].ijk == d.receptors[n].ijk);
    CHECK(r.receptors[n].donor == d.receptors[n].donor);
    CHECK(r.receptors[n].weights == d.receptors[n].weights);
  }
  CHECK_THROWS_WITH(read_dci(file), Catch::Contains("no such DCI file"));
}

TEST_CASE("patches that only overlap one another cover the domain together, curved boundaries included", "[connectivity]") {
  // sphere_buoyancy: six overlapping cube-sphere patches between two spherical walls, no
  // background. No point is outside the domain (the centre of each face, which no other patch
  // covers, is a field point), and the receptors on the walls, which lie outside the other
  // patches' chords of the concave outer wall, find donors (with a slight extrapolation).
  const Assembly a = load_assembly(case_file("sphere_buoyancy"));
  ConnectivityEngine engine(a);
  const DomainConnectivity d = engine.assemble(grid_transforms(a));
  CHECK(d.orphans.empty());
  double lowest = 1;
  for (const Receptor& r : d.receptors)
    for (int c = 0; c < 8; ++c) lowest = std::min(lowest, r.weights[c]);
  CHECK(lowest > -0.02);
  for (std::size_t g = 0; g < a.grids.size(); ++g) {
    const StructuredBlock& b = a.grids[g].block;
    for (int k = 0; k < b.nk(); ++k) CHECK(d.iblank[g][b.index(b.ni() / 2, b.nj() / 2, k)] == 1);
    // Holes only where two fringes meet at a patch's corners: receptors whose stencil reaches no field point.
    CHECK(engine.last_stats().grids[g].holes < b.point_count() / 40);
  }
}

TEST_CASE("grids that do not overlap give listed orphans", "[connectivity]") {
  Assembly a = cylinder_in_box(2);
  StructuredBlock& c = a.grids[0].block;
  for (std::size_t n = 0; n < c.point_count(); ++n) c.x()[n] += 20;  // far outside the background
  const DomainConnectivity d = assemble_once(a);
  CHECK(d.orphans.size() == 2 * 65);  // the two overset layers of the O-grid (the seam twin j = nj-1 included)
  for (const Orphan& o : d.orphans) {
    CHECK(o.grid == 0);
    CHECK(o.ijk.i >= 15);
  }
}

TEST_CASE("bad assemblies are refused with the grid, the place and what to do", "[connectivity]") {
  Assembly left = cylinder_in_box(1);
  StructuredBlock& b = left.grids[1].block;
  for (std::size_t n = 0; n < b.point_count(); ++n) b.x()[n] = -b.x()[n];  // mirror: left-handed
  CHECK_THROWS_WITH(ConnectivityEngine(left), Catch::Contains("'background'") && Catch::Contains("left-handed"));

  Assembly open = sphere_in_box(2e4);
  open.grids[2].faces[KMin] = FaceKind::None;  // one of the six sphere faces is no wall
  CHECK_THROWS_WITH(ConnectivityEngine(open), Catch::Contains("object 'sphere'") && Catch::Contains("does not close"));

  const auto file = std::filesystem::temp_directory_path() / ("bad_assembly_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "assembly: {name: bad}\nobjects:\n  - name: hull\ngrids:\n  - name: g\n    object: hul\n"
                         "    generate: {kind: box, nk: 1}\n";
  CHECK_THROWS_WITH(load_assembly(file.string()), Catch::Contains(file.string() + ":6:") && Catch::Contains("unknown object 'hul'"));
  std::ofstream(file) << "assembly: {name: bad}\ngrids:\n  - name: g\n    generate: {kind: box, nk: 1}\n"
                         "    boundaries: {i_min: wal}\n";
  CHECK_THROWS_WITH(load_assembly(file.string()), Catch::Contains(":5:") && Catch::Contains("wal"));
  std::filesystem::remove(file);
}
