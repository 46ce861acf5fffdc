// Forces on walls that overlap (issue 6, item 4): the weights of connectivity::wall_weights make
// each piece of a body's surface count once. Checked by the force of a hydrostatic pressure
// p = -z (buoyancy, Archimedes: F = V, 2D: F = the area) on a sphere and on a circle covered by
// overlapping patches, against the analytic value and against the same body's point-matched grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "shared/grid_generators/grid_generators.hpp"
#include "solver/flow/wall_forces.hpp"
#include "solver/overset/overlapping_walls.hpp"
#include "suggar_like/wall_weights.hpp"
#include "tests/test_support.hpp"

using namespace towtank;
using namespace towtank::connectivity;

namespace {

constexpr double kRadius = 0.5;

std::vector<StructuredBlock> cube_sphere(int n_face, int overlap, const std::string& faces) {
  const std::string yaml = "kind: cube_sphere\nradius: 0.5\nouter_radius: 0.6\nnk: 3\nwall_spacing: 0\nn_face: " + std::to_string(n_face) +
                           "\noverlap: " + std::to_string(overlap) + "\nfaces: \"" + faces + "\"\n";
  return generate_grid(config::check(yaml, "test.yaml", generate_section_spec(), "."), faces);
}

// The six faces of a cube-sphere as six grids of object "sphere": walls at k_min, the rest overset
// (point-matched faces when overlap is 0, overlapping patches otherwise).
Assembly sphere_patches(int n_face, int overlap) {
  Assembly a;
  a.source = "sphere_patches";
  for (const char* f : {"xp", "xm", "yp", "ym", "zp", "zm"}) {
    AssemblyGrid g;
    g.entry = f;
    g.object = "sphere";
    g.block = cube_sphere(n_face, overlap, f).front();
    g.faces.fill(FaceKind::Overset);
    g.faces[KMin] = FaceKind::Wall;
    a.grids.push_back(g);
  }
  return a;
}

struct Hydrostatic {
  double force;  // the vertical pressure force of p = -(vertical coordinate)
  double area;   // the wall area counted
};

// p = -z (2D: -y) on the walls of the assembly's grids, their forces weighted or not.
template <int D>
Hydrostatic hydrostatic(const Assembly& a, bool weighted) {
  std::vector<StructuredBlock> blocks;
  std::vector<int> groups;
  for (const AssemblyGrid& g : a.grids) blocks.push_back(g.block), groups.push_back(static_cast<int>(groups.size()));
  const DualMesh<D> mesh(blocks, {}, groups);
  std::vector<bool> walls(static_cast<std::size_t>(mesh.patch_count()), false);
  for (std::size_t g = 0; g < a.grids.size(); ++g)
    for (int f = 0; f < 2 * D; ++f)
      if (a.grids[g].faces[static_cast<std::size_t>(f)] == FaceKind::Wall) walls[2 * D * g + static_cast<std::size_t>(f)] = true;
  const std::vector<double> zero(mesh.nodes(), 0.0);
  std::vector<double> p(mesh.nodes());
  for (std::size_t n = 0; n < mesh.nodes(); ++n) p[n] = -mesh.point(n)[D - 1];
  const overset::OverlappingWalls w = overset::overlapping_walls(a, mesh);
  const std::vector<double>* weights = weighted && !w.face_weight.empty() ? &w.face_weight : nullptr;
  std::array<const std::vector<double>*, D> velocity;
  velocity.fill(&zero);
  const WallForce<D> f = wall_force<D>(mesh, velocity, p, 1, walls, WallForce<D>::Vector::Zero(), weights);
  double area = 0;
  const auto& faces = mesh.boundary_faces();
  for (std::size_t e = 0; e < faces.size(); ++e)
    if (walls[static_cast<std::size_t>(faces[e].patch)]) area += (weights ? (*weights)[e] : 1.0) * faces[e].area.norm();
  return {f.pressure[D - 1], area};
}

}  // namespace

TEST_CASE("Overlapping patches on a sphere: each piece of its surface counts once", "[wall_weights]") {
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3), area = 4 * std::numbers::pi * kRadius * kRadius;
  const Hydrostatic weighted = hydrostatic<3>(sphere_patches(25, 4), true);
  const Hydrostatic plain = hydrostatic<3>(sphere_patches(25, 4), false);
  INFO("buoyancy: weighted " << weighted.force / volume - 1 << ", unweighted " << plain.force / volume - 1 << "; area " << weighted.area / area - 1);
  // The measure: the analytic buoyancy within 0.5 % (measured -0.29 %: the faceted sphere).
  CHECK(std::abs(weighted.force / volume - 1) < 5e-3);
  CHECK(std::abs(weighted.area / area - 1) < 5e-3);
  // Counting the overlaps twice is far off.
  CHECK(plain.force / volume - 1 > 0.2);
}

TEST_CASE("Overlapping sphere patches: the weighted buoyancy converges at second order, as the point-matched grid's", "[wall_weights]") {
  // What is left is the faceting of the sphere (the patches' cells past the cube edges are larger
  // than the point-matched faces', so their error is about 1.5 times larger), not the weights.
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  std::array<double, 2> matched{}, weighted{};
  for (int level = 0; level < 2; ++level) {
    const int n = level ? 33 : 17, overlap = level ? 6 : 3;
    matched[static_cast<std::size_t>(level)] = hydrostatic<3>(sphere_patches(n, 0), true).force / volume - 1;
    weighted[static_cast<std::size_t>(level)] = hydrostatic<3>(sphere_patches(n, overlap), true).force / volume - 1;
  }
  const double order_matched = std::log2(matched[0] / matched[1]), order_weighted = std::log2(weighted[0] / weighted[1]);
  INFO("errors: point-matched " << matched[0] << " -> " << matched[1] << " (order " << order_matched << "), overlapping weighted " << weighted[0]
                                << " -> " << weighted[1] << " (order " << order_weighted << ")");
  CHECK(order_matched > 1.9);
  CHECK(order_weighted > 1.8);
  CHECK(std::abs(weighted[1]) < 2 * std::abs(matched[1]));
  // No overlap: nothing weighted.
  const Assembly a = sphere_patches(9, 0);
  std::vector<StructuredBlock> blocks;
  for (const AssemblyGrid& g : a.grids) blocks.push_back(g.block);
  CHECK(overset::overlapping_walls(a, DualMesh3d(blocks, {}, {0, 1, 2, 3, 4, 5})).face_weight.empty());
}

TEST_CASE("The weights of overlapping sphere patches converge with the samples per quarter", "[wall_weights]") {
  const Assembly a = sphere_patches(13, 2);
  double previous = 0;
  std::vector<double> error;
  for (int m : {2, 8, 32}) {
    const WallWeights w = wall_weights(a, m);
    CHECK(w.overlapped.size() == 4);  // every face but xp and xm (which only xp precedes, opposite) is partly covered
    double sum = 0;
    for (const auto& grid : w.weight)
      for (double v : grid[KMin]) sum += v;
    error.push_back(std::abs(sum - previous));
    previous = sum;
  }
  INFO("change of the summed weights from m = 2 to 8: " << error[1] << ", from 8 to 32: " << error[2]);
  CHECK(error[2] < 0.5 * error[1]);
}

TEST_CASE("A patch that lies on an earlier one counts nothing, the earlier one everything", "[wall_weights]") {
  Assembly a = sphere_patches(9, 1);
  a.grids.resize(2);
  a.grids[1] = a.grids[0];
  a.grids[1].entry = "copy";
  a.grids[1].block = cube_sphere(9, 1, "xp").front();
  const WallWeights w = wall_weights(a);
  for (double v : w.weight[0][KMin]) CHECK(v == 1.0);
  for (double v : w.weight[1][KMin]) CHECK(v == 0.0);
  REQUIRE(w.overlapped.size() == 1);
  CHECK(w.overlapped[0] == "xp.k_min");
  // Faces that are no walls have no weights; their lookups give 1.
  CHECK(w.weight[1][KMax].empty());
  CHECK(w.at(1, KMax, 0, 0, 2) == 1.0);
  // A hole of the first (a corner point at the wall) takes its panel out: the copy counts there.
  std::vector<std::vector<bool>> holes(2);
  for (std::size_t g = 0; g < 2; ++g) holes[g].assign(a.grids[g].block.point_count(), false);
  holes[0][a.grids[0].block.index(0, 0, 0)] = true;
  const WallWeights h = wall_weights(a, 16, &holes);
  CHECK(h.at(0, KMin, 0, 0, 0) == 0.0);  // its only panel is out
  CHECK(h.at(1, KMin, 0, 0, 0) == 1.0);  // the copy's point there counts fully
  // Three of the point's four quarters (by area, not quite 3/4) still count; the fourth on the copy.
  CHECK(h.at(0, KMin, 1, 1, 0) > 0.6);
  CHECK(h.at(0, KMin, 1, 1, 0) < 0.8);
  CHECK(h.at(0, KMin, 1, 1, 0) + h.at(1, KMin, 1, 1, 0) == Approx(1).margin(1e-12));
  CHECK(h.at(1, KMin, 4, 4, 0) == 0.0);
}

TEST_CASE("Two overlapping arcs around a circle: its area once (planar walls)", "[wall_weights]") {
  // Arcs from 80 to 280 degrees and from 260 to 460, overlapping at the top and the bottom (where
  // they count most): i radial from the wall, j counter-clockwise.
  auto arc = [](const std::string& name, double from_degrees, int nj) {
    return test::block_of(name, 3, nj, 1, [&](int i, int j, int) {
      const double t = (from_degrees + 200.0 * j / (nj - 1)) * std::numbers::pi / 180, r = kRadius + 0.05 * i;
      return Eigen::Vector3d(r * std::cos(t), r * std::sin(t), 0);
    });
  };
  Assembly a;
  a.source = "arcs";
  for (auto [name, from] : {std::pair{"left", 80.0}, std::pair{"right", 260.0}}) {
    AssemblyGrid g;
    g.entry = name;
    g.object = "cylinder";
    g.block = arc(name, from, 81);
    g.faces.fill(FaceKind::None);
    g.faces[IMin] = FaceKind::Wall;
    g.faces[IMax] = g.faces[JMin] = g.faces[JMax] = FaceKind::Overset;
    a.grids.push_back(g);
  }
  const double disc = std::numbers::pi * kRadius * kRadius, perimeter = 2 * std::numbers::pi * kRadius;
  const Hydrostatic weighted = hydrostatic<2>(a, true), plain = hydrostatic<2>(a, false);
  INFO("area (2D buoyancy) " << weighted.force / disc - 1 << " unweighted " << plain.force / disc - 1 << "; perimeter " << weighted.area / perimeter - 1);
  // 161 chords of 2.5 degrees inscribe the circle to 2e-4; the borders cost less than a sample each.
  CHECK(std::abs(weighted.force / disc - 1) < 1e-3);
  CHECK(std::abs(weighted.area / perimeter - 1) < 1e-3);
  CHECK(plain.force / disc - 1 > 0.2);  // 2 x 20 degrees at |y| = R: +22 %
}
