#include "solver/overset/overset_motion.hpp"

#include <algorithm>
#include <chrono>

namespace towtank::overset {

template <int D>
MovingOverset<D>::MovingOverset(const connectivity::Assembly& assembly, std::vector<int> groups, DualMesh<D>& mesh, IncompressibleFlow<D>& flow,
                                ConnectivityBackend& backend, ObjectMotion motion, DonorOrder donors)
    : assembly_(assembly), groups_(std::move(groups)), mesh_(mesh), flow_(flow), backend_(backend), motion_(std::move(motion)), donors_(donors),
      reference_(connectivity::grid_transforms(assembly)) {
  // One centre per group, so that blocks joined within a group get one rigid grid velocity.
  std::vector<Eigen::Vector3d> sum(groups_.size(), Eigen::Vector3d::Zero());
  std::vector<double> count(groups_.size(), 0);
  for (int b = 0; b < mesh_.block_count(); ++b)
    for (const auto& x : mesh_.block_points(b)) {
      sum[static_cast<std::size_t>(groups_[static_cast<std::size_t>(b)])].template head<D>() += x;
      count[static_cast<std::size_t>(groups_[static_cast<std::size_t>(b)])] += 1;
    }
  for (int b = 0; b < mesh_.block_count(); ++b) {
    const auto g = static_cast<std::size_t>(groups_[static_cast<std::size_t>(b)]);
    centre_.push_back(sum[g] / count[g]);
  }
  const double t = flow_.time(), dt = flow.time_step();
  const std::vector<protocol::ObjectPlacement> start = motion_(t);
  history_ = {block_placements(start), block_placements(motion_(t - dt))};
  mesh_.place(history_[0]);
  flow_.move_grids(std::vector<GridVelocity>(static_cast<std::size_t>(mesh_.block_count())),
                   overset_nodes(mesh_, request(t, start, flow_.steps_done(), 0), assembly_.source, assembly_.accept_orphans, donors_));
}

template <int D>
std::vector<RigidTransform> MovingOverset<D>::block_placements(const std::vector<protocol::ObjectPlacement>& objects) {
  for (const auto& p : objects) assembly_.objects.set_local(p.object, p.local);
  const std::vector<RigidTransform> now = connectivity::grid_transforms(assembly_);
  std::vector<RigidTransform> placed;
  for (std::size_t g = 0; g < now.size(); ++g) placed.push_back(now[g] * reference_[g].inverse());
  return placed;
}

template <int D>
connectivity::DomainConnectivity MovingOverset<D>::request(double t, const std::vector<protocol::ObjectPlacement>& objects, std::int64_t step,
                                                          int iteration) {
  ConnectivityRequest r;
  r.step = step;
  r.iteration = iteration;
  r.time = t;
  r.objects = objects;
  return backend_.update(r);
}

template <int D>
std::vector<RigidTransform> MovingOverset<D>::move_to(double t, const std::vector<protocol::ObjectPlacement>& objects, int iteration, MovingStep& out) {
  const double dt = flow_.time_step();
  const double waited = backend_.wait_seconds();
  const connectivity::DomainConnectivity dci = request(t, objects, flow_.steps_done() + 1, iteration);
  out.connectivity_seconds += backend_.wait_seconds() - waited;
  ++out.requests;
  const std::vector<RigidTransform> now = block_placements(objects);
  mesh_.place(now);
  const bool bdf2 = flow_.steps_done() > 0;  // as the flow's time derivative
  std::vector<GridVelocity> velocity;
  for (std::size_t b = 0; b < now.size(); ++b)
    velocity.push_back(grid_velocity(centre_[b], now[b], history_[0][b], bdf2 ? &history_[1][b] : nullptr, dt));
  flow_.move_grids(std::move(velocity), overset_nodes(mesh_, dci, assembly_.source, assembly_.accept_orphans, donors_));
  out.roles.uncovered += flow_.role_changes().uncovered;
  out.roles.covered += flow_.role_changes().covered;
  out.roles.new_receptors += flow_.role_changes().new_receptors;
  out.roles.new_receptor_jump = std::max(out.roles.new_receptor_jump, flow_.role_changes().new_receptor_jump);
  return now;
}

template <int D>
MovingStep MovingOverset<D>::step() {
  MovingStep out;
  const double t = flow_.time() + flow_.time_step();
  std::vector<RigidTransform> now = move_to(t, motion_(t), 0, out);
  std::function<void(int)> again;
  if (iteration_motion_)
    again = [&](int outer) {
      if (const auto objects = iteration_motion_(t, outer)) now = move_to(t, *objects, outer, out);
    };
  out.flow = flow_.step(again);
  out.receptors = flow_.overset().count(NodeRole::Receptor);
  out.holes = flow_.overset().count(NodeRole::Hole);
  history_ = {now, history_[0]};
  return out;
}

template class MovingOverset<2>;
template class MovingOverset<3>;

}  // namespace towtank::overset
