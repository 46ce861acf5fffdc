// The flow solver on overset grids: the connectivity's node roles (set_overset), the receptors'
// interpolation, and the pressure level of a closed overset domain (docs/flow-solver.md,
// "Overset grids"). The receptors' rows of the pressure matrix and their velocities in the face
// fluxes are in pressure_correction.cpp (build_pressure_pattern, correct_pressure), which takes
// the receptors' pressures substituted (pressure_columns, here).
#include "shared/error.hpp"
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

template <int D>
void IncompressibleFlow<D>::set_overset(OversetNodes nodes) {
  if (nodes.role.size() != mesh_.nodes())
    throw std::invalid_argument("set_overset: " + std::to_string(nodes.role.size()) + " roles for " + std::to_string(mesh_.nodes()) + " nodes");
  for (const auto& e : mesh_.boundary_faces())
    if (patches_[static_cast<std::size_t>(e.patch)].kind == BoundaryKind::Overset && nodes.role[e.node] == NodeRole::Field)
      throw InputError("overset side " + mesh_.patch_name(e.patch) + ": " + mesh_.describe(e.node) +
                       " is a field point of the connectivity, so nothing gives its values. Its grid must overlap another one there "
                       "(an overset side's points are receptors); or give the side a boundary condition");
  // The quadratic face fluxes' gradients' gradients would reach the holes: off on overset grids.
  if (opt_.quadratic_face_fluxes.value_or(false) && !nodes.receptors.empty())
    throw InputError("solver.quadratic_face_fluxes is not available on overset grids yet (the gradients' gradients would reach the holes); "
                     "leave it out of the case file for this assembly (it is then off)");
  quadratic_fluxes_on_ = opt_.quadratic_face_fluxes.value_or(nodes.receptors.empty());
  if (!quadratic_fluxes_on_) quadratic_flux_.clear(), quadratic_flux_b_.clear();
  if (opt_.time_consistent_smoothing) keep_smoothing_between_field_points(nodes.role);
  overset_ = std::move(nodes);
  // 3D overset grids: BoomerAMG's strong threshold back at 0.25 (0.5 suits one grid in 3D). On
  // the coarse assembly of cases/translating_sphere (a cube-sphere in a refinement box in a
  // background, 19k nodes, a fifth of them receptors) the sphere's impulsive start took 8
  // correctors of 500 iterations without converging at 0.5 (and at 0.7), 78 per solve at 0.25;
  // at rest in a stream the later steps took about the same at either.
  if constexpr (D == 3) pressure_solver_.set_strong_threshold(overset_.receptors.empty() ? 0.5 : 0.25);
  // Receptor rows (interpolation, not diagonally dominant) want the symmetric sweeps: with one
  // sweep each way the 2D translating cylinder took 17.1 pressure iterations a solve instead of
  // 8.3, and 35 % more time (docs/performance.md).
  pressure_solver_.set_smoothing(overset_.receptors.empty() ? HypreSolver::Smoothing::ForwardBackward : HypreSolver::Smoothing::Symmetric);
  setup_equations();
}

// The time-consistent smoothing's old parts R = F_f - S_f . avg(v) (FlowOptions::
// time_consistent_smoothing) are kept only at the faces between two field points; the others take
// the averaged old velocities' smoothing (R = 0). A receptor's velocity is its donors'
// interpolation, whose donors and weights change as the grids move, and a hole's is the fill's
// (Eq. 56, after its fluxes): R there is no smoothing part. Called where a step stores R (with
// the roles it ran with) and when the roles change (with the new ones), so that a face joins the
// field without one. On the oscillating cylinder's g1 (docs/flow-solver.md, known defect 5) the
// force's largest change in a step was 1.65 with R kept everywhere, 0.20 so, 0.21 without the
// option.
template <int D>
void IncompressibleFlow<D>::keep_smoothing_between_field_points(const std::vector<NodeRole>& role) {
  for (std::size_t f = 0; f < mesh_.faces().size(); ++f)
    if (role[mesh_.faces()[f].a] != NodeRole::Field || role[mesh_.faces()[f].b] != NodeRole::Field) smoothing_old_[f] = smoothing_prev_[f] = 0.0;
}

// f_r = sum_d w_d f_d at the owned receptors (not those with a velocity condition), all from the values before (a receptor may be
// another's donor: filled in order, the result would depend on the order and so on the number of
// MPI ranks), then the halo exchanged. Chains of receptors settle over the correctors; the
// momentum and pressure solves hold every receptor row exactly.
template <int D>
void IncompressibleFlow<D>::interpolate_receptors(Components& f) const {
  if (overset_.receptors.empty()) return;
  std::vector<double> value(overset_.receptors.size());
  for (std::size_t c = 0; c < D; ++c) {
    for (std::size_t r = 0; r < overset_.receptors.size(); ++r) {
      if (!part_->owns(overset_.receptors[r])) continue;
      double sum = 0;
      for (std::size_t e = overset_.donor_start[r]; e < overset_.donor_start[r + 1]; ++e) sum += overset_.donors[e].second * f[c][overset_.donors[e].first];
      value[r] = sum;
    }
    for (std::size_t r = 0; r < overset_.receptors.size(); ++r)
      if (part_->owns(overset_.receptors[r]) && interpolated_velocity(overset_.receptors[r])) f[c][overset_.receptors[r]] = value[r];
  }
  exchange(f);
}

// The pressures a continuity row takes for node m's: p_m itself, or where m is a receptor its
// donors', sum_d w_d p_d (its row p_r - sum_d w_d p_d = 0 substituted). The field rows then couple
// the grids directly, which BoomerAMG handles far better than the chain field -> receptor ->
// donor (DFG 2D-1 overset, 129 around: 32 iterations per solve with the chain). One level: a
// donor that is itself a receptor stays a column (its own row holds it), and the halo reaches it.
template <int D>
std::vector<std::pair<std::size_t, double>> IncompressibleFlow<D>::pressure_columns(std::size_t m) const {
  const std::size_t r = receptor_index_[m];
  if (r == SparseMatrix::npos || pressure_fixed_[m]) return {{m, 1.0}};
  return {overset_.donors.begin() + static_cast<long>(overset_.donor_start[r]), overset_.donors.begin() + static_cast<long>(overset_.donor_start[r + 1])};
}

// volume_response_ = x with A x = -V_k on the field rows whose pressure is solved (the response
// to a uniform source; once per matrix), from the last one or from zero. Returns the iterations.
template <int D>
int IncompressibleFlow<D>::solve_volume_response(bool from_zero) {
  const std::size_t lo = part_->first(), hi = part_->last();
  std::vector<double> b(hi - lo, 0.0), x = from_zero || volume_response_.empty() ? std::vector<double>(hi - lo, 0.0) : owned_part(volume_response_);
  for (std::size_t k = lo; k < hi; ++k)
    if (field(k) && !pressure_fixed_[k]) b[k - lo] = -mesh_.volume(k);
  const int iterations = solve(pressure_solver_, pressure_matrix_, b, x, false, "pressure").iterations;
  volume_response_.assign(mesh_.nodes(), 0.0);
  set_owned_part(volume_response_, x);
  part_->exchange({&volume_response_});
  return iterations;
}

// A closed domain's pressure is fixed at one node (its level), whose continuity is then not
// solved. On one grid the continuity rows sum to the boundary's net flux, spread by volume, so the
// level node's row holds by itself. On overset grids they do not sum to zero (fluxes into
// receptors cross no other field cell), and the remainder would collect at the level node as a
// point source. Spread it too: a uniform source lambda per unit volume over the field nodes,
// p = p_a + lambda p_b with A p_b = -V (solved once per matrix) and lambda chosen so that the
// level node's continuity holds. lambda is O(h^2), as the boundary's remainder. Returns the
// pressure iterations it took.
template <int D>
int IncompressibleFlow<D>::balance_closed_overset(const std::vector<double>& predicted, double level_source, bool first) {
  const int iterations = first ? solve_volume_response(false) : 0;
  const std::vector<double>& level_response = volume_response_;
  // Net outflow of the level node with p_ (and the predicted fluxes), and with p_b alone.
  double out_a = 0, out_b = 0;
  if (part_->owns(level_node_)) {
    for (std::size_t i = 0; i < local_faces_.size(); ++i) {
      const auto& face = mesh_.faces()[local_faces_[i]];
      if (face.a != level_node_ && face.b != level_node_) continue;
      const double sign = face.a == level_node_ ? 1.0 : -1.0;
      double fa = predicted[local_faces_[i]], fb = 0;
      for (std::size_t t = term_start_[i]; t < term_start_[i + 1]; ++t)
        fa += term_value_[t] * p_[terms_[t].node], fb += term_value_[t] * level_response[terms_[t].node];
      out_a += sign * fa, out_b += sign * fb;
    }
    out_a += boundary_outflow(level_node_) - level_source;
    out_b -= mesh_.volume(level_node_);
  }
  const double lambda = -part_->sum(out_a) / part_->sum(out_b);
  for (std::size_t k = 0; k < p_.size(); ++k) p_[k] += lambda * level_response[k];
  return iterations;
}

// This file's members of both instantiations (the class is instantiated in incompressible_flow.cpp).
#define TOWTANK_OVERSET_MEMBERS(D)                                                                              \
  template void IncompressibleFlow<D>::set_overset(OversetNodes);                                               \
  template void IncompressibleFlow<D>::keep_smoothing_between_field_points(const std::vector<NodeRole>&);       \
  template void IncompressibleFlow<D>::interpolate_receptors(Components&) const;                                \
  template int IncompressibleFlow<D>::balance_closed_overset(const std::vector<double>&, double, bool);        \
  template int IncompressibleFlow<D>::solve_volume_response(bool);                                              \
  template std::vector<std::pair<std::size_t, double>> IncompressibleFlow<D>::pressure_columns(std::size_t) const;
TOWTANK_OVERSET_MEMBERS(2)
TOWTANK_OVERSET_MEMBERS(3)
#undef TOWTANK_OVERSET_MEMBERS

}  // namespace towtank
