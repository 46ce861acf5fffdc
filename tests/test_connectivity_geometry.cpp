// The connectivity engine's geometry: trilinear weights and their inverse, donor search by cell
// walks, and the inside test of closed wall surfaces.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "shared/error.hpp"
#include "suggar_like/body_surface.hpp"
#include "suggar_like/grid_locator.hpp"
#include "suggar_like/sphere_in_box.hpp"
#include "suggar_like/trilinear_cell.hpp"

using namespace towtank;
using namespace towtank::connectivity;

namespace {

CellCorners distorted_cell() {
  CellCorners c;
  for (int q = 0; q < 8; ++q) {
    const double a = q & 1, b = (q >> 1) & 1, d = q >> 2;
    c.x[q] = {a + 0.2 * b * d, b + 0.15 * a - 0.1 * d * a, d + 0.25 * a * b};
  }
  return c;
}

// A warped, stretched 3D block: x = s + 0.1 sin(pi t), y = t^1.3 + 0.1 s u, z = u + 0.05 sin(pi s).
StructuredBlock warped_block(int n) {
  StructuredBlock b("warped", n, n + 3, n + 1);
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        const double s = double(i) / (b.ni() - 1), t = double(j) / (b.nj() - 1), u = double(k) / (b.nk() - 1);
        b.set_point(i, j, k, {s + 0.1 * std::sin(M_PI * t), std::pow(t, 1.3) + 0.1 * s * u, u + 0.05 * std::sin(M_PI * s)});
      }
  return b;
}

}  // namespace

TEST_CASE("trilinear weights sum to one and reproduce the corners' positions", "[connectivity]") {
  const CellCorners c = distorted_cell();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d xi(u(rng), u(rng), u(rng));
    const CellWeights w = trilinear_weights(xi, false);
    double sum = 0;
    for (double v : w) sum += v;
    CHECK(sum == Approx(1).margin(1e-15));
    const Eigen::Vector3d x = trilinear_point(c, xi);
    const Inversion inv = invert_trilinear(c, x);
    REQUIRE(inv.converged);
    CHECK((inv.xi - xi).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("the weights follow the corner order of ARCHITECTURE.md", "[connectivity]") {
  // Corner c sits at (c & 1, (c >> 1) & 1, c >> 2): its weight there is 1 and the others 0.
  for (int c = 0; c < 8; ++c) {
    const CellWeights w = trilinear_weights(Eigen::Vector3d(c & 1, (c >> 1) & 1, c >> 2), false);
    for (int q = 0; q < 8; ++q) CHECK(w[q] == (q == c ? 1.0 : 0.0));
  }
  const CellWeights planar = trilinear_weights(Eigen::Vector3d(0.25, 0.5, 0.9), true);
  CHECK(planar[0] == Approx(0.375));
  CHECK(planar[1] == Approx(0.125));
  CHECK(planar[4] == 0.0);
  CHECK(planar[7] == 0.0);
}

TEST_CASE("the cell walk finds the cell of any point inside a warped block and rejects points outside", "[connectivity]") {
  const StructuredBlock b = warped_block(13);
  const GridLocator loc(b, false);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> ci(0, b.ni() - 2), cj(0, b.nj() - 2), ck(0, b.nk() - 2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 500; ++n) {
    const IJK cell{ci(rng), cj(rng), ck(rng)};
    const Eigen::Vector3d xi(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p = trilinear_point(loc.corners(cell), xi);
    const IJK far{0, 0, 0};
    const auto hit = loc.locate(p, n % 2 ? &far : nullptr);
    REQUIRE(hit);
    CHECK(hit->cell == cell);
    CHECK((trilinear_point(loc.corners(hit->cell), hit->xi) - p).norm() < 1e-13);
  }
  CHECK_FALSE(loc.locate(Eigen::Vector3d(0.5, 0.5, 1.3)));
  CHECK_FALSE(loc.locate(Eigen::Vector3d(-0.2, 0.5, 0.5)));
}

TEST_CASE("the cell walk wraps across an O-grid seam", "[connectivity]") {
  StructuredBlock b("ring", 9, 33, 1);
  for (int j = 0; j < 33; ++j)
    for (int i = 0; i < 9; ++i) {
      const double th = j == 32 ? 0 : 2 * M_PI * j / 32, r = 1 + 0.1 * i;
      b.set_point(i, j, 0, {r * std::cos(th), r * std::sin(th), 0});
    }
  const GridLocator loc(b, true);
  const IJK start{4, 1, 0};  // just above the seam; the point is just below it
  const auto hit = loc.locate(Eigen::Vector3d(1.45 * std::cos(-0.05), 1.45 * std::sin(-0.05), 0), &start);
  REQUIRE(hit);
  CHECK(hit->cell.j == 31);
  CHECK(hit->cell.i == 4);
}

TEST_CASE("a cube-sphere wall surface contains exactly the points inside the faceted sphere", "[connectivity]") {
  const Assembly a = sphere_in_box(2e4);
  std::vector<const AssemblyGrid*> walls;
  for (const auto& g : a.grids)
    if (g.object == "sphere" && g.has_face(FaceKind::Wall)) walls.push_back(&g);
  const BodySurface s = BodySurface::from_walls("sphere", walls, "test");
  // The facets lie within the sagitta of the sphere of radius 0.5: points clear of that band are
  // inside or outside as the sphere says.
  const double band = 0.5 * (1 - std::cos(M_PI / 2 / (walls.front()->block.ni() - 1)));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double r = p.norm();
    if (std::abs(r - 0.5) < 2 * band) continue;
    ++checked;
    CHECK(s.contains(p) == (r < 0.5));
  }
  CHECK(checked > 15000);
  // Rays that run exactly through facet edges and vertices (the axes, the cube's diagonals).
  CHECK(s.contains(Eigen::Vector3d(0, 0, 0)));
  CHECK(s.contains(Eigen::Vector3d(0.1, 0.1, 0.1)));
  CHECK_FALSE(s.contains(Eigen::Vector3d(-0.7, 0, 0)));
  CHECK_FALSE(s.contains(Eigen::Vector3d(-0.7, 0.2, 0.2)));
}

TEST_CASE("a half body is closed by its symmetry plane and a wall that does not close is an error", "[connectivity]") {
  // Half a cylinder's O-grid (y >= 0) of a planar assembly: the wall is a half circle, the
  // symmetry faces lie on y = 0.
  StructuredBlock b("half", 9, 17, 1);
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 9; ++i) {
      const double th = M_PI * j / 16, r = 0.5 + 0.1 * i;
      b.set_point(i, j, 0, {r * std::cos(th), j == 16 ? 0.0 : r * std::sin(th), 0});
    }
  AssemblyGrid g;
  g.block = b;
  g.object = "half";
  g.faces[IMin] = FaceKind::Wall;
  g.faces[JMin] = FaceKind::Symmetry;
  g.faces[JMax] = FaceKind::Symmetry;
  const BodySurface s = BodySurface::from_walls("half", {&g}, "test");
  CHECK(s.contains(Eigen::Vector3d(0.1, 0.2, 0)));
  CHECK(s.contains(Eigen::Vector3d(0.1, -0.2, 0)));  // the mirror half
  CHECK_FALSE(s.contains(Eigen::Vector3d(0.1, -0.6, 0)));
  g.faces[JMin] = g.faces[JMax] = FaceKind::None;
  CHECK_THROWS_WITH(BodySurface::from_walls("half", {&g}, "test.yaml"),
                    Catch::Contains("object 'half'") && Catch::Contains("does not close") && Catch::Contains("2 open ends"));
}
