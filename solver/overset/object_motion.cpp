#include "solver/overset/object_motion.hpp"

#include "shared/error.hpp"
#include "solver/motions/motion_case.hpp"

namespace towtank::overset {

ObjectMotion object_motion(const config::Section& c, const connectivity::Assembly& assembly) {
  if (!c.has("bodies")) return {};
  // Prescribed motions need no gravity; a case with a Froude number gets its weight right anyway.
  const double gravity = c.section("flow").has("froude") ? 1 / (c.section("flow").get_real("froude") * c.section("flow").get_real("froude")) : 0.0;
  struct Moved {
    motions::SixDofBody body;
    RigidTransform file_placement;
  };
  std::vector<Moved> bodies;
  for (const config::Section& e : c.list("bodies")) {
    const std::string name = e.get_text("name");
    if (!assembly.objects.contains(name))
      e.fail("name", "no object '" + name + "' in the assembly " + assembly.source + ": a body moves the object of its name (list it under objects:)");
    motions::SixDofBody body = motions::make_body(e, gravity);
    if (!body.all_held())
      e.fail("name", "body '" + name + "' has a predicted degree of freedom; the flow on moving grids takes prescribed motions for now "
                     "(fixed or prescribed for each degree of freedom)");
    bodies.push_back({std::move(body), assembly.objects.local(name)});
  }
  return [bodies = std::move(bodies)](double t) {
    std::vector<protocol::ObjectPlacement> out;
    for (const Moved& m : bodies) out.push_back({m.body.name(), m.body.held_placement(t) * m.file_placement});
    return out;
  };
}

}  // namespace towtank::overset
