#include "solver/flow/flow_case.hpp"

#include <algorithm>
#include <sstream>

#include "shared/error.hpp"

namespace towtank {

namespace {
const std::vector<std::string> kSideNames = {"imin", "imax", "jmin", "jmax"};
}

config::SectionSpec boundary_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {choice("side", kSideNames, "the side of the grid: i = 0, i = ni-1, j = 0, j = nj-1").required(),
            choice("type", {"wall", "inlet", "outlet"}, "the boundary condition").required()};
  s.selector = "type";
  s.variants["wall"] = {"no-slip wall moving with `velocity` (a lid, a moving wall)",
                        {vector3("velocity", "wall velocity (U0); z ignored in 2D").with_default(Eigen::Vector3d(0, 0, 0))}};
  s.variants["inlet"] = {"velocity inlet", {vector3("velocity", "inflow velocity (U0)").required()}};
  s.variants["outlet"] = {"fixed pressure, zero-gradient velocity", {real("pressure", "outlet pressure").with_default(0.0)}};
  s.unique_in_list = {"side"};
  return s;
}

config::SectionSpec solver_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {integer("correctors", "PISO pressure corrections per step").at_least(1).at_most(10).with_default(2LL),
            integer("outer_iterations", "momentum re-assemblies per step (nonlinear iterations)").at_least(1).at_most(50).with_default(1LL),
            choice("convection", {"upwind2", "upwind1"}, "convection scheme: second- or first-order upwind").with_default(std::string("upwind2")),
            real("momentum_tolerance", "relative residual of the momentum solves").above(0).at_most(0.1).with_default(1e-8),
            real("pressure_tolerance", "relative residual of the pressure solves").above(0).at_most(0.1).with_default(1e-8),
            real("steady_tolerance", "stop when max |dv/dt| falls below this (0: run to time.end)").at_least(0).with_default(0.0),
            integer("progress_every", "print a progress line every this many steps").at_least(1).with_default(50LL),
            integer("vtk_every", "write the fields as VTK every this many steps (0: at the end only)").at_least(0).with_default(0LL)};
  return s;
}

config::SectionSpec sample_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("name", "the sample's name: samples/<name>.csv").required(),
            integer("i", "sample the grid line i = const (all j)").at_least(0),
            integer("j", "sample the grid line j = const (all i)").at_least(0)};
  s.exactly_one_of = {{"i", "j"}};
  s.unique_in_list = {"name"};
  return s;
}

namespace {
std::string sides_problem(const std::string& text) {
  std::stringstream in(text);
  std::string word;
  int n = 0;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    if (std::find(kSideNames.begin(), kSideNames.end(), word) == kSideNames.end())
      return "'" + word + "' is not a side (imin, imax, jmin, jmax)";
    ++n;
  }
  return n == 0 ? "name at least one side" : "";
}
}  // namespace

config::SectionSpec forces_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("walls", "the sides whose force is integrated, e.g. 'jmin' or 'imin,jmin'").required().rule(sides_problem),
            real("reference_length", "L_ref of the coefficients C = F / (U0^2 L_ref / 2)").above(0).with_default(1.0),
            vector3("moment_centre", "the point moments are taken about").with_default(Eigen::Vector3d(0, 0, 0))};
  return s;
}

config::SectionSpec probe_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("name", "the probe's name: columns <name>_u, <name>_v, <name>_p of probes.csv").required(),
            vector3("point", "where (z ignored in 2D); interpolated bilinearly in the grid cell that holds it").required()};
  s.unique_in_list = {"name"};
  return s;
}

std::array<bool, 4> force_walls(const config::Section& forces) {
  std::array<bool, 4> walls{};
  std::stringstream in(forces.get_text("walls"));
  std::string word;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    walls[static_cast<std::size_t>(std::find(kSideNames.begin(), kSideNames.end(), word) - kSideNames.begin())] = true;
  }
  return walls;
}

std::array<BoundaryCondition2d, 4> boundary_conditions(const config::Section& c) {
  std::array<BoundaryCondition2d, 4> sides;
  if (!c.has("boundaries")) return sides;
  for (const config::Section& b : c.list("boundaries")) {
    const std::size_t side = static_cast<std::size_t>(std::find(kSideNames.begin(), kSideNames.end(), b.get_text("side")) - kSideNames.begin());
    const std::string& type = b.get_text("type");
    BoundaryCondition2d& bc = sides[side];
    if (type == "outlet") {
      bc.kind = BoundaryCondition2d::Kind::Outlet;
      bc.pressure = b.get_real("pressure");
    } else {
      bc.kind = type == "wall" ? BoundaryCondition2d::Kind::Wall : BoundaryCondition2d::Kind::Inlet;
      bc.velocity = b.get_vector("velocity").head<2>();
    }
  }
  return sides;
}

FlowOptions2d flow_options(const config::Section& c) {
  const config::Section& flow = c.section("flow");
  if (!flow.has("reynolds")) flow.fail("reynolds", "the flow solver needs a Reynolds number (flow: {reynolds: ...})");
  const config::Section& s = c.section("solver");
  FlowOptions2d o;
  o.reynolds = flow.get_real("reynolds");
  o.time_step = c.section("time").get_real("step");
  o.correctors = static_cast<int>(s.get_int("correctors"));
  o.outer_iterations = static_cast<int>(s.get_int("outer_iterations"));
  o.second_order_upwind = s.get_text("convection") == "upwind2";
  o.momentum_tolerance = s.get_real("momentum_tolerance");
  o.pressure_tolerance = s.get_real("pressure_tolerance");
  return o;
}

}  // namespace towtank
