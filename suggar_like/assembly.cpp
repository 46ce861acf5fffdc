#include "suggar_like/assembly.hpp"

#include <cmath>

#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "shared/grid_quality.hpp"

namespace towtank::connectivity {

const char* face_name(int face) {
  static const char* names[] = {"i_min", "i_max", "j_min", "j_max", "k_min", "k_max"};
  return names[face];
}

const char* to_string(FaceKind k) {
  switch (k) {
    case FaceKind::None: return "none";
    case FaceKind::Wall: return "wall";
    case FaceKind::Overset: return "overset";
    case FaceKind::FarField: return "far_field";
    case FaceKind::Symmetry: return "symmetry";
    case FaceKind::Seam: return "seam";
  }
  return "?";
}

bool AssemblyGrid::has_face(FaceKind k) const {
  for (FaceKind f : faces)
    if (f == k) return true;
  return false;
}

namespace {

RigidTransform hybrid_transform(const RigidTransform& world, const Dofs& f, const Eigen::Vector3d& c) {
  const EulerAngles all = euler_angles_of(world.rotation);
  const EulerAngles kept{f[3] ? all.roll : 0.0, f[4] ? all.pitch : 0.0, f[5] ? all.yaw : 0.0};
  const Eigen::Vector3d moved = world.apply(c) - c;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a)
    if (f[a]) shift[a] = moved[a];
  return RigidTransform::translation_by(shift) * RigidTransform::rotation_about(j1(kept), c);
}

std::string grid_label(const Assembly& a, std::size_t g) {
  return a.source + ": grid " + std::to_string(g) + " '" + a.grids[g].block.name() + "' (entry '" +
         a.grids[g].entry + "')";
}

void check_seam(const Assembly& a, std::size_t g) {
  const StructuredBlock& b = a.grids[g].block;
  const auto [lo, hi] = b.bounding_box();
  const double tol = 1e-9 * std::max(1.0, (hi - lo).norm());
  for (int k = 0; k < b.nk(); ++k)
    for (int i = 0; i < b.ni(); ++i)
      if ((b.point(i, 0, k) - b.point(i, b.nj() - 1, k)).norm() > tol)
        throw InputError(grid_label(a, g) + ": j_min and j_max are declared a seam but the points (" +
                         std::to_string(i) + ", 0, " + std::to_string(k) + ") and (" + std::to_string(i) + ", " +
                         std::to_string(b.nj() - 1) + ", " + std::to_string(k) +
                         ") differ; declare the faces as what they are, or fix the grid");
}

void check_faces(const Assembly& a, std::size_t g) {
  const AssemblyGrid& grid = a.grids[g];
  if (grid.block.is_planar() && (grid.faces[KMin] != FaceKind::None || grid.faces[KMax] != FaceKind::None))
    throw InputError(grid_label(a, g) + ": a planar block (nk = 1) has no k_min/k_max faces");
  const bool seam_lo = grid.faces[JMin] == FaceKind::Seam, seam_hi = grid.faces[JMax] == FaceKind::Seam;
  for (int f : {IMin, IMax, KMin, KMax})
    if (grid.faces[f] == FaceKind::Seam)
      throw InputError(grid_label(a, g) + ": face " + face_name(f) +
                       " is a seam; seams are j_min with j_max (the O-grid convention of cylinder_ogrid)");
  if (seam_lo != seam_hi) throw InputError(grid_label(a, g) + ": a seam needs both j_min and j_max declared 'seam'");
  if (seam_lo) check_seam(a, g);
}

}  // namespace

std::vector<RigidTransform> grid_transforms(const Assembly& a) {
  std::vector<RigidTransform> t;
  t.reserve(a.grids.size());
  for (const AssemblyGrid& g : a.grids) {
    if (g.object.empty() || g.motion == MotionClass::Static) {
      t.push_back(RigidTransform::identity());
      continue;
    }
    const RigidTransform world = a.objects.world(g.object);
    if (g.motion == MotionClass::Object) {
      t.push_back(world);
    } else {
      const auto c = a.reference_points.find(g.object);
      t.push_back(hybrid_transform(world, g.follows, c == a.reference_points.end() ? Eigen::Vector3d::Zero() : c->second));
    }
  }
  return t;
}

void validate_assembly(const Assembly& a) {
  if (a.grids.empty()) throw InputError(a.source + ": the assembly has no grids");
  for (std::size_t g = 0; g < a.grids.size(); ++g) {
    const AssemblyGrid& grid = a.grids[g];
    if (!grid.object.empty() && !a.objects.contains(grid.object))
      throw InputError(grid_label(a, g) + ": unknown object '" + grid.object + "'; list it under objects:");
    if (grid.block.is_planar() != a.grids[0].block.is_planar())
      throw InputError(grid_label(a, g) + ": planar and 3D blocks cannot be assembled together");
    if (grid.has_face(FaceKind::Wall) && grid.motion == MotionClass::Hybrid)
      throw InputError(grid_label(a, g) + ": a wall face must move with its object (motion: object), not hybrid");
    check_faces(a, g);
    const BlockQuality q = check_block(grid.block, 1);
    if (q.bad_cells() > 0) {
      const BadCell& c = q.listed.front();
      throw InputError(grid_label(a, g) + ": " + std::to_string(q.bad_cells()) + " bad cells, the first at (" +
                       std::to_string(c.cell.i) + ", " + std::to_string(c.cell.j) + ", " + std::to_string(c.cell.k) +
                       ") is " + to_string(c.defect) +
                       (q.all_left_handed() ? "; the block is left-handed: reverse one index direction" : "; fix the grid"));
    }
  }
}

}  // namespace towtank::connectivity
