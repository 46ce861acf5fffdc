#pragma once
// The time loop of a flow on moving overset grids with prescribed motions (seed paper Figure 4,
// "Solution strategy"; docs/flow-solver.md, "Moving grids"). Each step:
//   1. the objects' placements at the step's end, t + dt, from their prescribed motions;
//   2. a connectivity request for them (step n+1, iteration 0), and the wait for it;
//   3. the grids moved there (DualMesh::place: every block by its object's transform, static
//      grids stay, hybrid ones follow their degrees of freedom), their grid velocities by
//      Eq. (57) from the last three placements (grid_velocity.hpp);
//   4. the flow given the connectivity and the grid velocities (move_grids: roles, receptors,
//      the relative convecting flux, moving walls by Eq. 58);
//   5. the flow's step: its nonlinear iterations (momentum, PISO correctors), then the Laplace
//      fill of the hole points (Eq. 56).
// A prescribed motion does not change within a step: one request per step is all it needs.
// Motions predicted from forces (the 6DOF issue) change at every nonlinear iteration: given an
// IterationMotion, the loop asks it before each outer iteration after the first (1, 2, ...) and,
// when it gives new placements, requests their connectivity (step n+1, that iteration), moves the
// grids there with their grid velocities from the same history, and the iteration goes on on them.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "solver/flow/incompressible_flow.hpp"
#include "solver/overset/connectivity_backend.hpp"
#include "solver/overset/overset_nodes.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::overset {

// The objects' local transforms (relative to their parents, as the assembly file's placements)
// at time t. Objects not listed keep the file's placement.
using ObjectMotion = std::function<std::vector<protocol::ObjectPlacement>(double t)>;
// The objects' local transforms at the step's end t for outer iteration `iteration` (1, 2, ...)
// of the step, or nothing when they are still those the step has (no request then).
using IterationMotion = std::function<std::optional<std::vector<protocol::ObjectPlacement>>(double t, int iteration)>;

struct MovingStep {
  StepReport flow;
  RoleChanges roles;         // hole <-> field switches the new connectivity made (summed over its requests)
  std::size_t receptors = 0, holes = 0;  // as the step ends
  int requests = 0;                 // connectivity requests of the step (1 + the iterations that moved)
  double connectivity_seconds = 0;  // waiting for this step's connectivity
};

template <int D>
class MovingOverset {
 public:
  // `mesh` must be the assembly's grids as assembly_blocks() gives them (block g = grids[g], at
  // the file's placements), `groups` its groups. Places the grids where the motion has them at
  // the flow's time and gives the flow their connectivity (a request for step
  // flow.steps_done(), iteration 0). ConnectivityLost when the backend gives none.
  MovingOverset(const connectivity::Assembly& assembly, std::vector<int> groups, DualMesh<D>& mesh, IncompressibleFlow<D>& flow,
                ConnectivityBackend& backend, ObjectMotion motion, DonorOrder donors = DonorOrder::Quadratic);

  // Motions that change within a step (none: one request per step).
  void set_iteration_motion(IterationMotion m) { iteration_motion_ = std::move(m); }

  MovingStep step();

 private:
  // The mesh's block transforms (from their reference) for the objects placed so.
  std::vector<RigidTransform> block_placements(const std::vector<protocol::ObjectPlacement>& objects);
  connectivity::DomainConnectivity request(double t, const std::vector<protocol::ObjectPlacement>& objects, std::int64_t step, int iteration);
  // The grids moved to `objects` at the step's end t (request, place, grid velocities, connectivity
  // to the flow); returns the block transforms.
  std::vector<RigidTransform> move_to(double t, const std::vector<protocol::ObjectPlacement>& objects, int iteration, MovingStep& out);
  connectivity::Assembly assembly_;  // its objects' placements follow the motion
  std::vector<int> groups_;
  DualMesh<D>& mesh_;
  IncompressibleFlow<D>& flow_;
  ConnectivityBackend& backend_;
  ObjectMotion motion_;
  IterationMotion iteration_motion_;
  DonorOrder donors_;
  std::vector<RigidTransform> reference_;  // the file's grid transforms (where the mesh was built)
  std::vector<Eigen::Vector3d> centre_;    // per block: its group's centroid, reference position
  std::vector<std::vector<RigidTransform>> history_;  // block placements at t, t - dt (most recent first)
};

}  // namespace towtank::overset
