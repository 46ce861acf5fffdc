#pragma once
// The prescribed motions of an overset case's objects: a case's `bodies:` entries named after
// objects of the assembly (docs/flow-solver.md, "Moving grids"). Each body's displacement and
// turn from where it starts (its degrees of freedom fixed or prescribed: sinusoids, PMM pure sway
// and yaw, ramps, tables) moves its object on top of the object's placement in the assembly
// file: local(t) = body placement(t) * file placement. Predicted degrees of freedom (motions
// from the fluid forces) are refused here: they come with the 6DOF coupling.
#include <vector>

#include "shared/config_schema.hpp"
#include "solver/overset/overset_motion.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::overset {

// The case's bodies as an ObjectMotion; an empty function when the case has none (the grids
// stay). InputError, naming the entry, for a body that is no object of the assembly or has a
// predicted degree of freedom.
ObjectMotion object_motion(const config::Section& case_root, const connectivity::Assembly& assembly);

}  // namespace towtank::overset
