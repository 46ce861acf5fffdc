#pragma once
// Point probes of a run: velocity and p at fixed points, interpolated (bilinearly in 2D,
// trilinearly in 3D) in the grid cell of a block that holds each point (found by the
// connectivity engine's cell search), one CSV row per step:
//   step,time,<name>_u,<name>_v,(<name>_w,)<name>_p,...
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "shared/structured_block.hpp"
#include "solver/mesh/dual_mesh.hpp"
#include "solver/overset/overset_nodes.hpp"
#include "suggar_like/grid_locator.hpp"
#include "suggar_like/trilinear_cell.hpp"

namespace towtank {

struct ProbePoint {
  std::string name;
  Eigen::Vector3d point;
};

template <int D>
class PointProbes {
 public:
  // InputError naming the probe when its point lies outside every block. A point in several
  // blocks (on an interface, or overlapping grids) is taken from the first whose cell there has
  // no hole corner (`roles`: the overset node roles, if any). 2D: the probes' z is ignored.
  // On moving grids `blocks` are where the mesh was built (its reference position), and the probes
  // stay where they are in space: relocate() finds them again after the mesh moved (`moving`: a
  // probe a body covers reads NaN instead of being refused).
  PointProbes(const std::vector<StructuredBlock>& blocks, const DualMesh<D>& mesh, std::vector<ProbePoint> probes, const std::string& where,
              const std::vector<NodeRole>* roles = nullptr, bool moving = false);
  ~PointProbes();
  // Finds the probes' cells again where the mesh's blocks are now (DualMesh::place), with the
  // node roles of the connectivity there. A probe a moving body covers now (only holes, or no
  // grid) reads NaN until it is uncovered; InputError when `moving` is false, as the constructor's.
  void relocate(const std::vector<NodeRole>* roles, bool moving = true);
  void write_header(std::ostream& out) const;
  // `fields`: the velocity components, then p.
  void write_row(std::ostream& out, long step, double time, const std::vector<const std::vector<double>*>& fields) const;
  bool empty() const { return probes_.empty(); }
  std::size_t size() const { return probes_.size(); }
  const Eigen::Vector3d& point(std::size_t k) const { return probes_[k].probe.point; }
  // The interpolation of a nodal field at probe k (NaN while a moving body covers it).
  double value(std::size_t k, const std::vector<double>& field) const;

 private:
  static constexpr int kCorners = D == 2 ? 4 : 8;
  struct Located {
    ProbePoint probe;
    std::array<std::size_t, kCorners> nodes;
    std::array<double, kCorners> weights;
  };
  std::vector<ProbePoint> points_;
  std::vector<Located> probes_;
  const DualMesh<D>& mesh_;
  std::string where_;
  std::vector<std::unique_ptr<connectivity::GridLocator>> locators_;  // of the blocks as built
  std::vector<double> planar_z_;                                      // 2D: each block's z
};

using PointProbes2d = PointProbes<2>;
using PointProbes3d = PointProbes<3>;

}  // namespace towtank
