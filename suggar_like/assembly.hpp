#pragma once
// A grid assembly: the blocks that overlap, the object each belongs to, how each moves, and what
// each of its faces is. Built from an assembly file (assembly_file.hpp, docs/assembly-files.md) or
// in code by the tests. The stored coordinates are never rewritten: motions are transforms.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "shared/object_hierarchy.hpp"
#include "shared/rigid_transform.hpp"
#include "shared/structured_block.hpp"

namespace towtank::connectivity {

// Faces in the order i_min, i_max, j_min, j_max, k_min, k_max.
enum Face { IMin, IMax, JMin, JMax, KMin, KMax };
const char* face_name(int face);

enum class FaceKind {
  None,      // a physical boundary of the solver's, or a block-to-block interface
  Wall,      // a body surface: cuts holes in the grids of other objects
  Overset,   // an outer boundary that takes its values from other grids: receptors
  FarField,  // the domain's outer boundary
  Symmetry,  // a symmetry plane that closes the walls of a half body
  Seam,      // j_min and j_max coincide (an O-grid); index walks wrap across it
};
const char* to_string(FaceKind k);

enum class MotionClass { Static, Object, Hybrid };

// Degrees of freedom a hybrid grid follows, in the order surge, sway, heave, roll, pitch, yaw.
using Dofs = std::array<bool, 6>;

struct AssemblyGrid {
  StructuredBlock block;
  std::string entry;   // the grids[] entry it came from (a multi-block file gives several blocks)
  std::string object;  // "" is the earth frame
  MotionClass motion = MotionClass::Static;
  Dofs follows{};
  std::array<FaceKind, 6> faces{};

  bool periodic_j() const { return faces[JMin] == FaceKind::Seam; }
  bool has_face(FaceKind k) const;
};

struct Assembly {
  std::string source;  // the assembly file, for messages
  std::vector<AssemblyGrid> grids;
  ObjectHierarchy objects;
  std::map<std::string, Eigen::Vector3d> reference_points;  // the point about which hybrid grids turn
  int fringe_layers = 2;     // index layers next to an overset face that are receptors
  double finer_ratio = 0.9;  // a donor cell is finer when its measure < finer_ratio x the point's
  bool accept_orphans = false;
};

// The transform of each grid from the hierarchy's current local transforms:
//   static: identity; object: world(object); hybrid: only the followed degrees of freedom of
//   world(object), the rotation taken about the object's reference point c:
//   x -> R_f (x - c) + c + P_f (T(c) - c), R_f from the followed z-y-x Euler angles, P_f the followed
//   translation components.
std::vector<RigidTransform> grid_transforms(const Assembly& assembly);

// Checks what the connectivity relies on: right-handed cells, seams that coincide, known objects,
// wall faces only on grids that move with their object. Throws InputError naming grid and point.
void validate_assembly(const Assembly& assembly);

}  // namespace towtank::connectivity
