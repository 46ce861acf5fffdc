// The median-dual mesh of hexahedral blocks (solver/mesh/dual_mesh.hpp, D = 3): every dual cell
// closes (the discrete geometric conservation law), volumes add up to the domain's, the boundary
// is a closed surface, gradients of linear fields are exact; blocks joined at a turned interface
// and an O-grid seam give the same mesh as one block; bad grids are refused naming the cell.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "shared/error.hpp"
#include "solver/mesh/dual_mesh.hpp"
#include "test_support.hpp"

using namespace towtank;

namespace {

using Map3 = std::function<Eigen::Vector3d(double, double, double)>;

// The unit cube, skewed, stretched and curved.
Eigen::Vector3d warped(double s, double t, double r) {
  return {s + 0.08 * std::sin(M_PI * s) * std::sin(M_PI * t) + 0.1 * t + 0.05 * r,
          0.6 * t * t + 0.4 * t + 0.05 * std::sin(2 * M_PI * s) * std::cos(M_PI * r),
          0.7 * r + 0.3 * r * r + 0.06 * std::sin(M_PI * s) * std::sin(M_PI * t)};
}

using test::block_of;

StructuredBlock whole(const Map3& f, int n, int m, int l) {
  return block_of("whole", n, m, l, [&](int i, int j, int k) { return f(double(i) / (n - 1), double(j) / (m - 1), double(k) / (l - 1)); });
}

double linear(const Eigen::Vector3d& x) { return 1.3 + 0.7 * x.x() - 2.1 * x.y() + 0.4 * x.z(); }

// max over nodes of |sum of the dual cell's area vectors| relative to its size V^(2/3).
double worst_closure(const DualMesh3d& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.nodes(), Eigen::Vector3d::Zero());
  for (const auto& f : mesh.faces()) sum[f.a] += f.area, sum[f.b] -= f.area;
  for (const auto& e : mesh.boundary_faces()) sum[e.node] += e.area;
  double worst = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) worst = std::max(worst, sum[n].norm() / std::pow(mesh.volume(n), 2.0 / 3.0));
  return worst;
}

double worst_gradient_error(const DualMesh3d& mesh) {
  std::vector<double> phi(mesh.nodes());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) phi[n] = linear(mesh.point(n));
  const auto g = mesh.gradient(phi);
  double worst = 0;
  for (const auto& gn : g) worst = std::max(worst, (gn - Eigen::Vector3d(0.7, -2.1, 0.4)).norm());
  return worst;
}

double total_volume(const DualMesh3d& mesh) {
  double v = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) v += mesh.volume(n);
  return v;
}

}  // namespace

TEST_CASE("3D dual cells close, add up to the domain and give exact gradients of linear fields", "[mesh3d]") {
  const DualMesh3d mesh(whole(warped, 9, 7, 6));
  CHECK(mesh.nodes() == 9u * 7u * 6u);
  CHECK(mesh.faces().size() == 8u * 7 * 6 + 9u * 6 * 6 + 9u * 7 * 5);
  CHECK(mesh.patch_count() == 6);
  CHECK(worst_closure(mesh) < 1e-13);
  CHECK(worst_gradient_error(mesh) < 1e-11);
  // The boundary is a closed surface: its areas sum to zero, and by the divergence theorem
  // (1/3) sum x . S is the enclosed volume, which the dual volumes fill exactly.
  Eigen::Vector3d closed = Eigen::Vector3d::Zero();
  double enclosed = 0;
  for (const auto& e : mesh.boundary_faces()) {
    closed += e.area;
    enclosed += mesh.point(e.node).dot(e.area) / 3;
  }
  CHECK(closed.norm() < 1e-13);
  // (the nodal x . S is not the pieces' own centroid, so that sum agrees at second order only)
  CHECK(total_volume(mesh) == Approx(enclosed).epsilon(0.01));
  // Each side's area: the kmin side of the unit cube's image has normal -z in the mean.
  Eigen::Vector3d kmin = Eigen::Vector3d::Zero();
  for (const auto& e : mesh.boundary_faces())
    if (e.patch == DualMesh3d::patch(0, Side::KMin)) kmin += e.area;
  CHECK(kmin.z() < 0);
  CHECK(mesh.patch_name(DualMesh3d::patch(0, Side::KMax)) == "whole.kmax");
}

TEST_CASE("a sheared box's dual volumes sum to its exact volume", "[mesh3d]") {
  // x = A s with a constant matrix: a parallelepiped of volume det A.
  Eigen::Matrix3d a;
  a << 2.0, 0.3, 0.1, 0.2, 1.5, -0.2, 0.1, 0.4, 0.8;
  const DualMesh3d mesh(whole([&](double s, double t, double r) { return (a * Eigen::Vector3d(s, t, r)).eval(); }, 6, 5, 4));
  CHECK(total_volume(mesh) == Approx(a.determinant()).epsilon(1e-13));
  CHECK(worst_gradient_error(mesh) < 1e-12);
}

// Gauss for the first moments: over a closed dual cell, sum_f (moment_f + midpoint_f area_f^T)
// + sum_b (moment_b + x_node area_b^T) = integral of x dS^T = V I (the flux of a linear field
// v = A x through the cell is then trace(A) V, its divergence). Returns the worst deviation over
// the interior nodes (boundary: false) or the boundary nodes (true), relative to V.
double worst_moment_closure(const DualMesh3d& mesh, bool boundary = false) {
  std::vector<Eigen::Matrix3d> sum(mesh.nodes(), Eigen::Matrix3d::Zero());
  for (const auto& f : mesh.faces()) {
    const Eigen::Matrix3d m = f.moment + f.midpoint * f.area.transpose();
    sum[f.a] += m, sum[f.b] -= m;
  }
  for (const auto& e : mesh.boundary_faces()) sum[e.node] += e.moment + mesh.point(e.node) * e.area.transpose();
  double worst = 0;
  for (std::size_t n = 0; n < mesh.nodes(); ++n)
    if (mesh.on_boundary(n) == boundary)
      worst = std::max(worst, (sum[n] - mesh.volume(n) * Eigen::Matrix3d::Identity()).norm() / mesh.volume(n));
  return worst;
}

TEST_CASE("3D dual faces' first moments close each cell (Gauss) and vanish on a uniform grid's interior", "[mesh3d]") {
  Eigen::Matrix3d a;
  a << 2.0, 0.3, 0.1, 0.2, 1.5, -0.2, 0.1, 0.4, 0.8;
  const DualMesh3d sheared(whole([&](double s, double t, double r) { return (a * Eigen::Vector3d(s, t, r)).eval(); }, 6, 5, 4));
  CHECK(worst_moment_closure(sheared) < 1e-12);
  CHECK(worst_moment_closure(sheared, true) < 1e-12);
  // Non-planar dual faces (triangulated for the moment, not for the volume): O(h^2) of V.
  CHECK(worst_moment_closure(DualMesh3d(whole(warped, 9, 9, 9))) < 2e-3);
  // The same on the curved sides, where a node's boundary pieces have different normals: 1.5e-4
  // and 2.4e-5 (with a moment of rank one, o area^T, as the pieces' centroid gave until
  // 2026-12-21, 0.14 and 0.080: first order, the O(h) continuity error of known defect 4).
  const double coarse = worst_moment_closure(DualMesh3d(whole(warped, 9, 9, 9)), true), fine = worst_moment_closure(DualMesh3d(whole(warped, 17, 17, 17)), true);
  WARN("boundary cells' moment closure, warped 9^3 / 17^3: " << coarse << " / " << fine);
  CHECK(fine < coarse / 3.5);
  const DualMesh3d cube(whole([](double s, double t, double r) { return Eigen::Vector3d(s, t, r); }, 5, 5, 5));
  for (const auto& f : cube.faces()) {
    const bool a_inside = !cube.on_boundary(f.a), b_inside = !cube.on_boundary(f.b);
    if (a_inside || b_inside) CHECK(f.moment.norm() < 1e-15);
    else CHECK(f.moment.norm() > 1e-3);  // on the boundary: one side of the edge only
  }
  // A face along the boundary z = 0, between (0.25, 0.25, 0) and (0.5, 0.25, 0): the half face
  // x = 0.375, 0.125 <= y <= 0.375, 0 <= z <= 0.125: moment = (centroid - midpoint) area^T.
  const auto& f = *std::find_if(cube.faces().begin(), cube.faces().end(), [&](const DualMesh3d::Face& g) {
    return (g.midpoint - Eigen::Vector3d(0.375, 0.25, 0)).norm() < 1e-12;
  });
  const double sign = f.area.x() > 0 ? 1 : -1;
  CHECK(f.area.norm() == Approx(0.25 * 0.125));
  CHECK((f.moment - sign * Eigen::Vector3d(0, 0, 0.0625) * Eigen::Vector3d(0.25 * 0.125, 0, 0).transpose()).norm() < 1e-15);
}

TEST_CASE("dual faces' second moments are those of the faces' rectangles on box grids", "[mesh3d]") {
  // Interior faces of a box grid with spacings hx, hy, hz: the face of an x edge is the hy x hz
  // rectangle centred on the edge's midpoint, integral of (x - m)(x - m)^T |dS| =
  // hy hz diag(0, hy^2, hz^2) / 12; the same in 2D for the hy segment of an x edge.
  const double hx = 0.25, hy = 0.4, hz = 0.1;
  const DualMesh3d box(whole([&](double s, double t, double r) { return Eigen::Vector3d(4 * hx * s, 4 * hy * t, 4 * hz * r); }, 5, 5, 5));
  const Eigen::Vector3d h(hx, hy, hz);
  int checked = 0;
  for (const auto& f : box.faces()) {
    if (box.on_boundary(f.a) || box.on_boundary(f.b)) continue;
    const int along = f.edge.cwiseAbs().maxCoeff() == std::abs(f.edge.x()) ? 0 : std::abs(f.edge.y()) > std::abs(f.edge.z()) ? 1 : 2;
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    const double area = h.prod() / h[along];
    for (int d = 0; d < 3; ++d)
      if (d != along) expected(d, d) = area * h[d] * h[d] / 12;
    CHECK((f.second_moment - expected).norm() < 1e-15);
    ++checked;
  }
  CHECK(checked == 3 * 2 * 3 * 3);  // the edges between two of the 27 inside nodes
  const DualMesh2d plane(block_of("plane", 5, 5, 1, [&](int i, int j, int) { return Eigen::Vector3d(hx * i, hy * j, 0); }));
  for (const auto& f : plane.faces()) {
    if (plane.on_boundary(f.a) || plane.on_boundary(f.b)) continue;
    const int along = std::abs(f.edge.x()) > std::abs(f.edge.y()) ? 0 : 1;
    const double across = along == 0 ? hy : hx;
    Eigen::Matrix2d expected = Eigen::Matrix2d::Zero();
    expected(1 - along, 1 - along) = across * across * across / 12;
    CHECK((f.second_moment - expected).norm() < 1e-15);
  }
}

TEST_CASE("boundary faces' second moments about their nodes are those of their rectangles on box grids", "[mesh3d]") {
  // A boundary node's face on a side of the box is, along each tangential direction d, the
  // interval [-h_d / 2, h_d / 2] about the node, or its half [0, h_d / 2] (or [-h_d / 2, 0]) at
  // the side's edges: integral of s_d^2 = (b^3 - a^3) / 3 times the other direction's length, and
  // of s_d s_e the product of the intervals' first moments (b^2 - a^2) / 2. 2D: the same for the
  // boundary segment. (The outlets' quadratic face fluxes take these.)
  const double hx = 0.25, hy = 0.4, hz = 0.1;
  const Eigen::Vector3d h(hx, hy, hz), size = 4 * h;
  auto interval = [](double x, double hd, double end) {  // [a, b] of the face about the node at x
    return std::pair<double, double>{x < 1e-12 ? 0.0 : -hd / 2, x > end - 1e-12 ? 0.0 : hd / 2};
  };
  const DualMesh3d box(whole([&](double s, double t, double r) { return Eigen::Vector3d(size.x() * s, size.y() * t, size.z() * r); }, 5, 5, 5));
  int checked = 0;
  for (const auto& e : box.boundary_faces()) {
    int normal = 0;
    e.area.cwiseAbs().maxCoeff(&normal);
    const Eigen::Vector3d x = box.point(e.node);
    Eigen::Vector3d length = Eigen::Vector3d::Zero(), first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
    for (int d = 0; d < 3; ++d) {
      if (d == normal) continue;
      const auto [a, b] = interval(x[d], h[d], size[d]);
      length[d] = b - a, first[d] = (b * b - a * a) / 2, second[d] = (b * b * b - a * a * a) / 3;
    }
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < 3; ++c) {
        if (d == normal || c == normal) continue;
        const int other = 3 - normal - d;
        expected(d, c) = d == c ? second[d] * length[other] : first[d] * first[c];
      }
    CHECK((e.second_moment - expected).norm() < 1e-15);
    ++checked;
  }
  CHECK(checked == 6 * 25);  // every node of each side once per side
  const DualMesh2d plane(block_of("plane", 5, 5, 1, [&](int i, int j, int) { return Eigen::Vector3d(hx * i, hy * j, 0); }));
  for (const auto& e : plane.boundary_faces()) {
    const int along = std::abs(e.area.x()) > std::abs(e.area.y()) ? 1 : 0;  // the tangent
    const double hd = along == 0 ? hx : hy;
    const auto [a, b] = interval(plane.point(e.node)[along], hd, 4 * hd);
    Eigen::Matrix2d expected = Eigen::Matrix2d::Zero();
    expected(along, along) = (b * b * b - a * a * a) / 3;
    CHECK((e.second_moment - expected).norm() < 1e-15);
  }
}

TEST_CASE("two 3D blocks joined at a turned interface are the one-block mesh", "[mesh3d]") {
  const int n = 9, m = 7, l = 5, h = 4;
  const StructuredBlock one = whole(warped, n, m, l);
  // s <= 1/2 as it is; s >= 1/2 turned about the k axis (i along +t, j along -s).
  const StructuredBlock left = block_of("left", h + 1, m, l, [&](int i, int j, int k) { return warped(double(i) / (n - 1), double(j) / (m - 1), double(k) / (l - 1)); });
  const StructuredBlock right =
      block_of("right", m, n - h, l, [&](int i, int j, int k) { return warped(double(n - 1 - j) / (n - 1), double(i) / (m - 1), double(k) / (l - 1)); });
  const DualMesh3d single(one), joined(std::vector<StructuredBlock>{left, right});
  REQUIRE(joined.nodes() == single.nodes());
  CHECK(joined.shared_nodes() == static_cast<std::size_t>(m * l));
  CHECK(joined.faces().size() == single.faces().size());
  CHECK(worst_closure(joined) < 1e-13);
  CHECK(worst_gradient_error(joined) < 1e-11);
  auto key = [](const Eigen::Vector3d& x) { return std::array<long, 3>{std::lround(x.x() * 1e9), std::lround(x.y() * 1e9), std::lround(x.z() * 1e9)}; };
  std::map<std::array<long, 3>, double> volume;
  for (std::size_t k = 0; k < single.nodes(); ++k) volume[key(single.point(k))] = single.volume(k);
  double worst = 0;
  for (std::size_t k = 0; k < joined.nodes(); ++k) worst = std::max(worst, std::abs(joined.volume(k) - volume.at(key(joined.point(k)))) / joined.volume(k));
  CHECK(worst < 1e-12);
  // The interface carries no boundary faces: the left block's imax is interior.
  for (const auto& e : joined.boundary_faces()) CHECK(e.patch != DualMesh3d::patch(0, Side::IMax));
}

TEST_CASE("a 3D O-grid's seam is interior and its annulus' boundaries are closed cylinders", "[mesh3d]") {
  // r in [0.5, 2], theta around (j = 0 == j = nj-1), z in [0, 1].
  const int ni = 9, nj = 25, nk = 4;
  const StructuredBlock ring = block_of("ring", ni, nj, nk, [&](int i, int j, int k) {
    const double r = 0.5 * std::pow(4.0, double(i) / (ni - 1)), th = 2 * M_PI * j / (nj - 1);  // right-handed: i out, j anticlockwise, k up
    return Eigen::Vector3d(r * std::cos(th), r * std::sin(th), double(k) / (nk - 1));
  });
  const DualMesh3d mesh(ring);
  CHECK(mesh.nodes() == static_cast<std::size_t>(ni * (nj - 1) * nk));
  CHECK(worst_closure(mesh) < 1e-13);
  CHECK(worst_gradient_error(mesh) < 1e-11);
  for (const auto& e : mesh.boundary_faces()) CHECK((e.patch != DualMesh3d::patch(0, Side::JMin) && e.patch != DualMesh3d::patch(0, Side::JMax)));
  // The volume is the polygonal annulus': 24-gon areas times the height.
  const double polygon = 0.5 * (nj - 1) * std::sin(2 * M_PI / (nj - 1));
  CHECK(total_volume(mesh) == Approx(polygon * (4 - 0.25)).epsilon(1e-12));
}

TEST_CASE("bad 3D grids are refused naming the block and the cell", "[mesh3d][errors]") {
  CHECK_THROWS_WITH(DualMesh3d(StructuredBlock("flat", 3, 3, 1)), Catch::Contains("block 'flat': the 3D solver needs a block with nk >= 2"));
  StructuredBlock folded = whole(warped, 5, 5, 5);
  folded.set_point(2, 2, 2, folded.point(2, 2, 2) + Eigen::Vector3d(0.6, 0, 0));  // pushed through its neighbour
  CHECK_THROWS_WITH(DualMesh3d(folded), Catch::Contains("block 'whole': hexahedron (i, j, k) = (") && Catch::Contains("folded"));
  StructuredBlock left_handed = block_of("mirror", 3, 3, 3, [](int i, int j, int k) { return Eigen::Vector3d(-i, j, k); });
  CHECK_THROWS_WITH(DualMesh3d(left_handed), Catch::Contains("left-handed"));
  CHECK_THROWS_WITH(DualMesh2d(whole(warped, 3, 3, 3)), Catch::Contains("the 2D solver needs a planar block"));
}

TEST_CASE("a 3D block periodic in i joins its sides and still closes", "[mesh3d][periodic]") {
  // A sheared box, x wiggled along y and z only, so that imax is imin moved by (2, 0, 0).
  const int n = 9;
  const StructuredBlock b = block_of("slab", n, 7, 5, [&](int i, int j, int k) {
    const double s = double(i) / (n - 1), t = j / 6.0, r = k / 4.0;
    return Eigen::Vector3d(2 * s + 0.1 * std::sin(M_PI * t) * std::cos(M_PI * r) + 0.2 * t, t, r + 0.05 * std::sin(2 * M_PI * s));
  });
  const DualMesh3d mesh(b, {{DualMesh3d::patch(0, Side::IMin), DualMesh3d::patch(0, Side::IMax)}});
  CHECK(mesh.nodes() == static_cast<std::size_t>((n - 1) * 7 * 5));
  REQUIRE(mesh.periods().size() == 1);
  CHECK((mesh.periods()[0] - Eigen::Vector3d(2, 0, 0)).norm() < 1e-12);
  CHECK(worst_closure(mesh) < 1e-13);
  CHECK(total_volume(mesh) == Approx(2.0).epsilon(1e-3));  // the wiggles in z change the volume at second order only
  for (const auto& e : mesh.boundary_faces()) CHECK((e.patch != DualMesh3d::patch(0, Side::IMin) && e.patch != DualMesh3d::patch(0, Side::IMax)));
}

TEST_CASE("boundary gradients are exact for quadratics across the wall, also where seams meet", "[mesh3d][periodic]") {
  // Periodic in x and z with curved seams: the wall nodes on both seams are shared by four block
  // points and take the quadratic least-squares fit; the others the three-point differences
  // (exact for quadratics in the grid parameter: y is linear along the lines across the wall).
  const int ni = 9, nj = 7, nk = 7;
  const StructuredBlock b = block_of("slab", ni, nj, nk, [&](int i, int j, int k) {
    const double s = double(i) / (ni - 1), t = double(j) / (nj - 1), r = double(k) / (nk - 1);
    return Eigen::Vector3d(2 * s + 0.1 * std::sin(2 * M_PI * s) * std::sin(M_PI * t) * std::cos(2 * M_PI * r), t, r + 0.1 * t);
  });
  const DualMesh3d mesh(b, {{DualMesh3d::patch(0, Side::IMin), DualMesh3d::patch(0, Side::IMax)},
                            {DualMesh3d::patch(0, Side::KMin), DualMesh3d::patch(0, Side::KMax)}});
  std::vector<double> phi(mesh.nodes());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) phi[n] = 3 * mesh.point(n).y() * mesh.point(n).y() - 2 * mesh.point(n).y();
  double worst = 0;
  int junctions = 0;
  for (const auto& e : mesh.boundary_faces()) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const auto& w = mesh.wall_gradient_stencil(e.node);
    for (const auto& [m, c] : w) g += c * phi[m];
    worst = std::max(worst, (g - Eigen::Vector3d(0, 6 * mesh.point(e.node).y() - 2, 0)).norm());
    if (w.size() > 12) ++junctions;  // the fit's stencil reaches two edges
  }
  CHECK(junctions == 2);  // (0, 0, 0) and (0, nj - 1, 0)
  CHECK(worst < 1e-10);
}
