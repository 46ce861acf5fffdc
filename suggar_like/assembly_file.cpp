#include "suggar_like/assembly_file.hpp"

#include <sstream>

#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "shared/grid_source.hpp"

namespace towtank::connectivity {
namespace {

const std::vector<std::string>& face_kind_words() {
  static const std::vector<std::string> w = {"none", "wall", "overset", "far_field", "symmetry", "seam"};
  return w;
}

const std::vector<std::string>& dof_words() {
  static const std::vector<std::string> w = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return w;
}

std::string dofs_problem(const std::string& text) {
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    bool known = false;
    for (const auto& d : dof_words()) known = known || d == word;
    if (!known) return "'" + word + "' is not a degree of freedom (surge, sway, heave, roll, pitch, yaw)";
  }
  return "";
}

Dofs parse_dofs(const std::string& text) {
  Dofs d{};
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    for (std::size_t a = 0; a < 6; ++a)
      if (dof_words()[a] == word) d[a] = true;
  }
  return d;
}

}  // namespace

const config::SectionSpec& assembly_schema() {
  using namespace config;
  static const SectionSpec spec = [] {
    SectionSpec object;
    object.keys = {
        text("name", "the object's name, unique in the list").required(),
        text("parent", "the object it moves with ('' for the earth frame)").with_default(std::string("")),
        vector3("reference_point", "the point it turns about (and hybrid grids follow)").with_default(Eigen::Vector3d(0, 0, 0)),
        vector3("translation", "displacement relative to its parent").with_default(Eigen::Vector3d(0, 0, 0)),
        vector3("rotation_deg", "roll, pitch, yaw in degrees (z-y-x) about the reference point").with_default(Eigen::Vector3d(0, 0, 0)),
    };
    object.unique_in_list = {"name"};
    SectionSpec faces;
    for (int f = 0; f < 6; ++f)
      faces.keys.push_back(choice(face_name(f), face_kind_words(), std::string("what the ") + face_name(f) + " face is")
                               .with_default(std::string("none")));
    SectionSpec grid = grid_source_spec();
    grid.keys.push_back(text("object", "the object the grid belongs to ('' for none: a static background)").with_default(std::string("")));
    grid.keys.push_back(choice("motion", {"object", "static", "hybrid"},
                               "moves with its object, stays put, or follows only some degrees of freedom")
                            .with_default(std::string("object")));
    grid.keys.push_back(text("follows", "hybrid grids: the degrees of freedom followed, e.g. 'surge,sway,yaw'")
                            .with_default(std::string(""))
                            .rule(dofs_problem));
    grid.keys.push_back(section("boundaries", faces, "what each face of the grid's blocks is (wall cuts holes, overset takes receptors)"));
    SectionSpec settings;
    settings.keys = {
        integer("fringe_layers", "index layers next to an overset face that are receptors").at_least(1).at_most(4).with_default(2LL),
        real("finer_ratio", "a donor cell counts as finer when its volume is below this times the point's").above(0).at_most(1).with_default(0.9),
        boolean("accept_orphans", "assemble exits 0 even with orphans (they are still listed)").with_default(false),
    };
    SectionSpec s;
    SectionSpec about;
    about.keys = {text("name", "the assembly's name").required(),
                  text("description", "one line on what it is").with_default(std::string(""))};
    s.keys = {
        section("assembly", about, "what the assembly is").required(),
        section_list("objects", object, "objects that own grids and move; the hierarchy by parent"),
        section_list("grids", grid, "the grids, in the order of the DCI's grid numbers").items(1),
        section("connectivity", settings, "connectivity settings"),
    };
    return s;
  }();
  return spec;
}

Assembly load_assembly(const std::string& file) {
  const config::Section root = config::load_file(file, assembly_schema());
  Assembly a;
  a.source = file;
  std::vector<std::pair<std::string, std::string>> parents;
  if (root.has("objects"))
    for (const auto& o : root.list("objects")) parents.emplace_back(o.get_text("name"), o.get_text("parent"));
  try {
    a.objects = ObjectHierarchy::from_parents(parents);
  } catch (const InputError& e) {
    throw InputError(file + ": objects: " + e.what());
  }
  if (root.has("objects"))
    for (const auto& o : root.list("objects")) {
      const Eigen::Vector3d deg = o.get_vector("rotation_deg") * (3.14159265358979323846 / 180.0);
      const Eigen::Vector3d c = o.get_vector("reference_point");
      a.reference_points[o.get_text("name")] = c;
      a.objects.set_local(o.get_text("name"), body_placement(o.get_vector("translation"), {deg[0], deg[1], deg[2]}, c));
    }
  for (const auto& entry : root.list("grids")) {
    const std::string object = entry.get_text("object");
    if (!object.empty() && !a.objects.contains(object))
      entry.fail("object", "unknown object '" + object + "'; list it under objects:");
    const std::string motion = entry.get_text("motion");
    if (motion == "hybrid" && entry.get_text("follows").empty())
      entry.fail("follows", "a hybrid grid must say which degrees of freedom it follows");
    std::array<FaceKind, 6> faces{};
    if (entry.has("boundaries"))
      for (int f = 0; f < 6; ++f) {
        const std::string& w = entry.section("boundaries").get_text(face_name(f));
        for (std::size_t q = 0; q < face_kind_words().size(); ++q)
          if (face_kind_words()[q] == w) faces[f] = static_cast<FaceKind>(q);
      }
    LoadedGrid loaded = load_grid_source(entry);
    for (StructuredBlock& b : loaded.blocks) {
      AssemblyGrid g;
      g.entry = loaded.name;
      g.object = object;
      g.motion = object.empty() || motion == "static" ? MotionClass::Static
                                                      : (motion == "hybrid" ? MotionClass::Hybrid : MotionClass::Object);
      g.follows = parse_dofs(entry.get_text("follows"));
      g.faces = faces;
      if (b.name().empty()) b.set_name(loaded.name);
      g.block = std::move(b);
      a.grids.push_back(std::move(g));
    }
  }
  if (root.has("connectivity")) {
    const auto& c = root.section("connectivity");
    a.fringe_layers = int(c.get_int("fringe_layers"));
    a.finer_ratio = c.get_real("finer_ratio");
    a.accept_orphans = c.get_bool("accept_orphans");
  }
  validate_assembly(a);
  return a;
}

}  // namespace towtank::connectivity
