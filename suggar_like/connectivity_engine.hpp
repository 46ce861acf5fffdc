#pragma once
// The connectivity engine: from an assembly and the current grid transforms, which points are
// field, receptor or hole, and the donor of every receptor (the seed paper's SUGGAR; design in
// docs/connectivity.md).
//
// 1. Hole cutting: points of a grid inside the closed wall surface of a body the grid does not
//    itself bound are holes (BodySurface, ray parity).
// 2. Donor search: every other point is searched in the other grids (GridLocator); a point is
//    searched in grid h only when it must have a donor (an overset fringe, or near a hole), when h
//    could be finer there (h's finest cell is finer than the point's), or, for a grid with overset
//    faces, until some grid is found to cover it: a point of such a grid that no other grid covers
//    is outside the domain and becomes a hole, except on its overset fringe, where it is an orphan
//    (so grids that do not overlap are reported, not silently blanked).
// 3. Decisions (implicit hole cutting / overlap minimisation): receptors are the points within
//    `fringe_layers` of an overset face and the points a finer grid can serve; field points whose
//    stencil reaches a hole become receptors; receptors whose stencil reaches no field point become
//    holes. The stencil is the 3x3x3 box plus +-2 along each index axis (second-order upwind).
// 4. Donors: the finest candidate cell without hole corners, cells of field points first. A
//    receptor a finer grid could serve but no valid cell can is made a field point again; a fringe
//    point next to a hole without a donor lets the hole grow by one layer (twice at most); what
//    remains without a donor is an orphan. A receptor's donor corners that are receptors only by
//    overlap minimisation go back to field points (kFreedDonorRatio). Steps 3-4 repeat until
//    nothing changes.
// 5. Weights: the trilinear weights at the receptor's parametric point in its donor cell.
//
// Motions: transforms map stored coordinates to world ones; searches run in each grid's stored
// frame, so the search trees and body surfaces are built once. A re-assembly starts every search
// from the donor cell the same point had last time, which makes small motions cheap.
#include <array>
#include <memory>
#include <vector>

#include "suggar_like/assembly.hpp"
#include "suggar_like/body_surface.hpp"
#include "shared/domain_connectivity.hpp"
#include "suggar_like/grid_locator.hpp"

namespace towtank::connectivity {

// Step 4 frees a receptor's donor cell of corners that are receptors only by overlap minimisation
// (they go back to field points, so no receptor takes its value from another receptor) when the
// donor cell is at most this many times the receptor's own (volume; area in a plane): one level of
// refinement by 2 in 3D. From a much coarser grid the chain stays (docs/flow-solver.md, defect 10).
inline constexpr double kFreedDonorRatio = 8;

struct GridCounts {
  std::size_t field = 0, receptors = 0, holes = 0, orphans = 0;
};

struct AssemblyStats {
  double hole_cutting_seconds = 0, search_seconds = 0, decision_seconds = 0, weight_seconds = 0;
  double total_seconds = 0;
  std::size_t searches = 0, passes = 0;
  std::vector<GridCounts> grids;
  std::size_t receptors() const;
  std::size_t orphans() const;
};

class ConnectivityEngine {
 public:
  explicit ConnectivityEngine(const Assembly& assembly);  // validates; keeps a reference
  ~ConnectivityEngine();

  DomainConnectivity assemble(const std::vector<RigidTransform>& transforms, long long step = 0, long long iteration = 0);
  const AssemblyStats& last_stats() const { return stats_; }
  const Assembly& assembly() const { return assembly_; }
  const GridLocator& locator(std::size_t grid) const { return *locators_[grid]; }

 private:
  struct Body {
    std::string object;
    BodySurface surface;
    std::size_t frame_grid;              // a grid whose transform moves the surface
    std::vector<bool> bounds;            // bounds[g]: grid g is one of the body's own grids
  };
  // A donor cell of another grid, or (cell == kMiss) the record that the point lies in no cell of
  // that grid, with `measure` a lower bound of its distance to the grid's points.
  static constexpr std::uint32_t kMiss = 0xffffffffu;
  struct Candidate {
    std::uint32_t cell;  // donor cell, numbered i-fastest over the donor grid's cells
    std::int16_t grid;
    float measure;
    std::array<float, 3> xi;  // where in the cell: the start of the next Newton iteration
    Eigen::Vector3d xi_vector() const { return {xi[0], xi[1], xi[2]}; }
  };
  struct GridState;

  void cut_holes(const std::vector<RigidTransform>& t);
  void search_donors(const std::vector<RigidTransform>& t);
  void search_grid(std::size_t g, const std::vector<RigidTransform>& t);
  bool decide();
  void set_statuses(std::size_t g);
  bool choose_donors(std::size_t g);
  bool free_donor_corners(std::size_t g);
  DomainConnectivity collect(const std::vector<RigidTransform>& t, long long step, long long iteration);

  const Assembly& assembly_;
  std::vector<std::unique_ptr<GridLocator>> locators_;
  std::vector<Body> bodies_;
  std::vector<std::unique_ptr<GridState>> state_;
  std::vector<RigidTransform> previous_transforms_;
  AssemblyStats stats_;
};

// Assembles once: validates, builds the engine and runs it with the assembly's own transforms.
DomainConnectivity assemble_once(const Assembly& assembly, AssemblyStats* stats = nullptr);

}  // namespace towtank::connectivity
