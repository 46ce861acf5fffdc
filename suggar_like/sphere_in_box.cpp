#include "suggar_like/sphere_in_box.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "shared/grid_generators/grid_generators.hpp"

namespace towtank::connectivity {
namespace {

std::vector<StructuredBlock> generate(const YAML::Node& node, const std::string& name) {
  const config::Section s = config::check_node(node, "sphere_in_box", generate_section_spec(), ".");
  return generate_grid(s, name);
}

YAML::Node box(double half, int n) {
  YAML::Node b;
  b["kind"] = "box";
  for (const char* x : {"x", "y", "z"}) {
    b[std::string(x) + "_min"] = -half;
    b[std::string(x) + "_max"] = half;
  }
  b["ni"] = n;
  b["nj"] = n;
  b["nk"] = n;
  return b;
}

}  // namespace

Assembly sphere_in_box(double total_points) {
  const int nf = std::max(5, int(std::lround(std::cbrt(0.25 * total_points / 6))));
  const int nr = std::max(5, int(std::lround(std::cbrt(0.25 * total_points))));
  const int nb = std::max(5, int(std::lround(std::cbrt(0.5 * total_points))));
  Assembly a;
  a.source = "sphere_in_box(" + std::to_string(total_points) + ")";
  a.objects = ObjectHierarchy::from_parents({{"sphere", ""}});
  a.reference_points["sphere"] = Eigen::Vector3d::Zero();
  YAML::Node sphere;
  sphere["kind"] = "cube_sphere";
  sphere["radius"] = 0.5;
  sphere["outer_radius"] = 1.0;
  sphere["n_face"] = nf;
  sphere["nk"] = nf;
  sphere["wall_spacing"] = 0.1 / nf;
  for (StructuredBlock& b : generate(sphere, "sphere")) {
    AssemblyGrid g;
    g.entry = "sphere";
    g.object = "sphere";
    g.motion = MotionClass::Object;
    g.faces[KMin] = FaceKind::Wall;
    g.faces[KMax] = FaceKind::Overset;
    g.block = std::move(b);
    a.grids.push_back(std::move(g));
  }
  AssemblyGrid refinement;
  refinement.entry = "refinement";
  refinement.object = "sphere";
  refinement.motion = MotionClass::Hybrid;
  refinement.follows = {true, true, true, false, false, false};
  refinement.faces = {FaceKind::Overset, FaceKind::Overset, FaceKind::Overset,
                      FaceKind::Overset, FaceKind::Overset, FaceKind::Overset};
  refinement.block = generate(box(1.3, nr), "refinement").front();
  a.grids.push_back(std::move(refinement));
  AssemblyGrid background;
  background.entry = "background";
  background.faces = {FaceKind::FarField, FaceKind::FarField, FaceKind::FarField,
                      FaceKind::FarField, FaceKind::FarField, FaceKind::FarField};
  background.block = generate(box(6.0, nb), "background").front();
  a.grids.push_back(std::move(background));
  return a;
}

}  // namespace towtank::connectivity
