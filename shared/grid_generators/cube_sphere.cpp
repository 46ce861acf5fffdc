// Six-block cube-sphere around a sphere of radius R centred at c. Face f has outward normal n and
// tangents (a, b) with a x b = n; its points are, with equiangular coordinates
// alpha, beta in [-pi/4, pi/4],
//   d = (n + tan(alpha) a + tan(beta) b) / |n + tan(alpha) a + tan(beta) b|,   x = c + r_k d,
// r_k = R + (R_out - R) s(k), s clustered at the wall with the first cell `wall_spacing`.
// (i, j, k) = (alpha, beta, radial) is right-handed on every face; neighbouring faces share
// their edge points exactly. With `overlap` = m > 0 each face reaches m cells past its cube
// edges (alpha, beta in [-pi/4 - m da, pi/4 + m da], da = (pi/2) / (n_face - 1)): the faces then
// overlap as overset patches (their i and j sides overset faces, their walls overlapping, as in
// docs/flow-solver.md "Overlapping walls"). `faces` keeps some of the six, e.g. "xp" alone: one
// block per assembly entry, so that neighbouring patches can be each other's donors.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "shared/error.hpp"
#include "shared/grid_generators/grid_generators.hpp"
#include "shared/grid_generators/stretching.hpp"

namespace towtank {
namespace {

struct Face {
  const char* suffix;
  Eigen::Vector3d n, a, b;
};

const std::array<Face, 6>& faces() {
  using V = Eigen::Vector3d;
  static const std::array<Face, 6> f = {{
      {"xp", V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)},
      {"xm", V(-1, 0, 0), V(0, 0, 1), V(0, 1, 0)},
      {"yp", V(0, 1, 0), V(0, 0, 1), V(1, 0, 0)},
      {"ym", V(0, -1, 0), V(1, 0, 0), V(0, 0, 1)},
      {"zp", V(0, 0, 1), V(1, 0, 0), V(0, 1, 0)},
      {"zm", V(0, 0, -1), V(0, 1, 0), V(1, 0, 0)},
  }};
  return f;
}

std::vector<config::KeySpec> sphere_options() {
  using namespace config;
  return {
      real("radius", "sphere radius").above(0).with_default(0.5),
      real("outer_radius", "radius of the outer boundary").above(0).with_default(5.0),
      integer("n_face", "points along each edge of a cube face (i and j)").at_least(2).at_most(20000).with_default(25LL),
      integer("nk", "points from the wall to the outer boundary").at_least(2).at_most(100000).with_default(33LL),
      real("wall_spacing", "first cell height at the wall (0: uniform radial spacing)").at_least(0).with_default(0.005),
      vector3("centre", "centre of the sphere").with_default(Eigen::Vector3d(0, 0, 0)),
      integer("overlap", "cells each face reaches past its cube edges (0: the faces meet point-matched; more: overlapping patches)")
          .at_least(0).at_most(1000).with_default(0LL),
      text("faces", "the faces made, of xp, xm, yp, ym, zp, zm, comma-separated (a single face is named after the grid alone)")
          .with_default(std::string("xp,xm,yp,ym,zp,zm")),
  };
}

// The faces named in `faces` ("xp,zm"), in the order of faces().
std::vector<const Face*> chosen_faces(const config::Section& o) {
  std::vector<const Face*> chosen;
  std::stringstream in(o.get_text("faces"));
  std::string word;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    const Face* f = nullptr;
    for (const Face& g : faces())
      if (word == g.suffix) f = &g;
    if (!f) o.fail("faces", "'" + word + "' is not a face: use xp, xm, yp, ym, zp, zm, comma-separated");
    if (std::find(chosen.begin(), chosen.end(), f) != chosen.end()) o.fail("faces", "'" + word + "' is named twice");
    chosen.push_back(f);
  }
  if (chosen.empty()) o.fail("faces", "names no face: use xp, xm, yp, ym, zp, zm, comma-separated");
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<StructuredBlock> make_sphere(const config::Section& o, const std::string& name) {
  const int nf = static_cast<int>(o.get_int("n_face")), nk = static_cast<int>(o.get_int("nk"));
  const int m = static_cast<int>(o.get_int("overlap")), n = nf + 2 * m;
  const double da = std::numbers::pi / 2 / (nf - 1);
  if (m > 0 && (nf - 1 + 2 * m) * da >= std::numbers::pi * 0.99)
    o.fail("overlap", "a face would reach across half the sphere; at most " + std::to_string(int(std::floor((0.99 * std::numbers::pi / da - nf + 1) / 2))) +
                          " cells for n_face " + std::to_string(nf));
  const std::vector<double> radii = wall_clustered_radii(o, nk);
  const Eigen::Vector3d c = o.get_vector("centre");
  const std::vector<const Face*> chosen = chosen_faces(o);
  std::vector<StructuredBlock> blocks;
  for (const Face* f : chosen) {
    StructuredBlock b(chosen.size() == 1 ? name : name + "_" + f->suffix, n, n, nk);
    // tan(+-pi/4) is +-1 only to rounding; make the cube edges exact so faces share points.
    auto t = [&](int idx) { return idx == m ? -1.0 : idx == m + nf - 1 ? 1.0 : std::tan(-std::numbers::pi / 4 + (idx - m) * da); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = (f->n + t(i) * f->a + t(j) * f->b).normalized();
        for (int k = 0; k < nk; ++k) b.set_point(i, j, k, c + radii[k] * d);
      }
    blocks.push_back(std::move(b));
  }
  return blocks;
}

}  // namespace

const GridGenerator cube_sphere_generator{"cube_sphere", "six-block cube-sphere around a sphere, wall at k = 0", sphere_options(),
                                          make_sphere};

}  // namespace towtank
