// The flow solver's boundary: which nodes take which condition (classify_nodes), the velocity
// conditions, the boundary-face fluxes and the faces cut by the boundary (docs/flow-solver.md,
// "Boundary conditions" and "Fluxes at the boundary", with the near-wall correction of the
// boundary nodes' continuity). The rest of IncompressibleFlow is in
// incompressible_flow.cpp.
#include <algorithm>

#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

namespace {
using Kind = BoundaryKind;
// What a boundary node is, in order of precedence (docs/flow-solver.md).
enum class Role { Interior = 0, Slip, Outlet, Velocity };

// Adds weight s on node m to a list of (node, weight), merging with m's entry if it has one.
template <class Vector>
void add_weight(std::vector<std::pair<std::size_t, Vector>>& weights, std::size_t m, const Vector& s) {
  auto it = std::find_if(weights.begin(), weights.end(), [m](const auto& e) { return e.first == m; });
  if (it == weights.end()) weights.push_back({m, s});
  else it->second += s;
}
}  // namespace

// A dual face whose ends both lie on the domain's boundary is cut by it: it lies on one side of
// its edge, its centroid O(h) from the edge midpoint where avg(v) is taken. Its flux gets the
// linear part, sum_c avg(grad v_c) . moment.col(c) with the boundary gradients (second order),
// as weights s_m on the velocities of the gradients' nodes: s_m = moment^T w_m / 2 for each
// end's weight w_m. Without it the continuity of a boundary node is off by O(h) of its volume
// where the velocity varies along the boundary (by O(1) at a box's corners), and its pressure
// converges at first order (the wall pressure of the cylinders, the cavity at Re 1000). Faces
// with an outlet node are left as they are: an outlet's continuity is not solved (its pressure
// is given), and its zero-gradient velocity carries the flux out as it comes.
template <int D>
void IncompressibleFlow<D>::find_cut_faces() {
  has_inner_face_ = boundary_nodes_with_inner_faces();
  auto outlet = [&](std::size_t k) { return velocity_patch_[k] < 0 && slip_normal_[k].isZero(); };
  for (std::size_t i = 0; i < local_faces_.size(); ++i) {
    const auto& face = mesh_.faces()[local_faces_[i]];
    if (!mesh_.on_boundary(face.a) || !mesh_.on_boundary(face.b) || outlet(face.a) || outlet(face.b)) continue;
    CutFace cut{i, {}};
    for (std::size_t end : {face.a, face.b})
      for (const auto& [m, w] : mesh_.wall_gradient_stencil(end)) add_weight(cut.weights, m, Vector(0.5 * face.moment.transpose() * w));
    // Drop the weights that vanish (on a grid orthogonal at the wall only the gradients' normal
    // parts meet the moment): they would only widen the pressure rows.
    double largest = 0;
    for (const auto& e : cut.weights) largest = std::max(largest, e.second.norm());
    cut.weights.erase(std::remove_if(cut.weights.begin(), cut.weights.end(), [&](const auto& e) { return e.second.norm() <= 1e-12 * largest; }),
                      cut.weights.end());
    cut_faces_.push_back(std::move(cut));
  }
  find_edge_rows();
  find_near_wall_weights();
}

// Near-wall rows: where the option is on, in a domain with an outlet or far field, or in a closed
// one with FlowOptions::near_wall_closed; not on closed overset grids (balance_closed_overset).
template <int D>
bool IncompressibleFlow<D>::near_wall_rows_on() const {
  return opt_.near_wall_curvature && (!closed_ || (opt_.near_wall_closed && overset_.receptors.empty()));
}

// The weights s_m of the near-wall correction of each owned boundary node with a velocity
// condition (correct_pressure: its continuity row takes sum_m s_m . v_m): over its inner faces
// to inside nodes b, S_out (G_a . d - (v_b - v_a)) / 4 with G_a the boundary gradient
// (second order) and d = x_b - x_a, the velocity's curvature along the edge that avg(v) misses,
// plus the face's linear part, sum_c G_a,c . M_out.col(c) with its first moment M_out.
// A node with no inner face (a box's edge or corner) takes it over its cut faces instead: none of
// its faces has an opposite, and the wall face opposite each is exact (a wall node's cut faces
// come in opposite pairs whose misses cancel, as inside). With the quadratic face fluxes on, such
// a node's row takes those instead (find_edge_rows). The correction is a row's, not a face's,
// so the continuity rows no longer sum to the boundary's flux. An outlet carries the difference;
// a closed domain (FlowOptions::near_wall_closed) spreads it by volume with the boundary's
// remainder (spread_near_wall_pressure; left on the level node it was a point source: the
// manufactured solution in the inlet-bounded square had pressure error 3.2 instead of 2.5e-4).
// Not on closed overset grids, whose level node balances the receptors' remainder instead
// (balance_closed_overset).
template <int D>
void IncompressibleFlow<D>::find_near_wall_weights() {
  near_wall_.clear();
  closed_near_wall_ = false;
  if (!near_wall_rows_on()) return;
  closed_near_wall_ = closed_;
  auto outlet = [&](std::size_t k) { return velocity_patch_[k] < 0 && slip_normal_[k].isZero() && mesh_.on_boundary(k); };
  const std::vector<char>& inner = has_inner_face_;
  std::vector<std::size_t> slot(mesh_.nodes(), SparseMatrix::npos);
  for (std::size_t f : local_faces_) {
    const auto& face = mesh_.faces()[f];
    const bool cut = mesh_.on_boundary(face.a) && mesh_.on_boundary(face.b);
    if ((!mesh_.on_boundary(face.a) && !mesh_.on_boundary(face.b)) || outlet(face.a) || outlet(face.b)) continue;
    for (int side = 0; side < 2; ++side) {
      const std::size_t wall = side == 0 ? face.a : face.b, other = side == 0 ? face.b : face.a;
      if (!mesh_.on_boundary(wall) || velocity_patch_[wall] < 0 || !part_->owns(wall) || (cut && inner[wall]) || edge_row_[wall]) continue;
      if (slot[wall] == SparseMatrix::npos) slot[wall] = near_wall_.size(), near_wall_.push_back({wall, {}});
      NearWall& row = near_wall_[slot[wall]];
      const Vector d = mesh_.point(other) - mesh_.point(wall), s = 0.25 * (side == 0 ? face.area : Vector(-face.area));
      add_weight(row.weights, wall, s);
      add_weight(row.weights, other, Vector(-s));
      // An inner face is not cut, but on a curved or stretched grid its centroid is O(h^2) off its
      // edge's midpoint; inside, the opposite face's offset cancels it.
      const double out = side == 0 ? 1.0 : -1.0;
      for (const auto& [m, w] : mesh_.wall_gradient_stencil(wall))
        add_weight(row.weights, m, Vector(w.dot(d) * s + (cut ? Vector::Zero() : Vector(out * (face.moment.transpose() * w)))));
    }
  }
}

// Per node: 1 where a boundary node has a local face to an inside node (an inner face). A box's
// edges and corners have none: only faces cut by the boundary.
template <int D>
std::vector<char> IncompressibleFlow<D>::boundary_nodes_with_inner_faces() const {
  std::vector<char> inner(mesh_.nodes(), 0);
  for (std::size_t f : local_faces_) {
    const auto& face = mesh_.faces()[f];
    if (mesh_.on_boundary(face.a) != mesh_.on_boundary(face.b)) inner[face.a] = inner[face.b] = 1;
  }
  return inner;
}

// avg(v) at a face misses v at its edge's midpoint by -d . (grad grad v) d / 8 (d = x_b - x_a).
// Inside, the opposite faces of a cell miss by the same and cancel; a boundary node's cell has
// none opposite its inner faces (its boundary faces are exact), so its continuity was off by
// O(h) of its volume where the velocity curves away from the wall, and its pressure converged at
// first order (known defect 4). Its row takes, for each inner face to an inside node, the missing
// S_out . (v_mid - avg(v)), v_mid from the quadratic along the edge through v_a, v_b and the
// boundary gradient G_a: sum_m s_m . v_m (find_near_wall_weights). Only that row: the inside
// node's cell keeps its cancelling pair. With v_m = h_m - D_m P G p the pressure part is implicit
// (wall_terms_; lagged by a corrector the fine grids oscillated, and left out it carried the jump
// of D G p at the wall, an O(h) error of its own); here the part of V: sum_m s_m . h_m.
template <int D>
void IncompressibleFlow<D>::update_near_wall_correction(const Components& v) {
  near_wall_correction_.assign(mesh_.nodes(), 0.0);
  for (const NearWall& row : near_wall_)
    for (const auto& [m, s] : row.weights)
      for (std::size_t c = 0; c < D; ++c) near_wall_correction_[row.node] += s[static_cast<int>(c)] * v[c][m];
}

// The pressure part of the near-wall corrections of all ranks' rows, sum_t c_t p_t (the
// level node's too, whose row is not solved): a closed domain spreads it with the boundary's
// remainder, so that the continuity rows sum to zero and the level node's holds by itself.
template <int D>
double IncompressibleFlow<D>::near_wall_pressure_outflow(const std::vector<double>& p) const {
  double sum = 0;
  for (std::size_t i = 0; i < near_wall_.size(); ++i) {
    if (!field(near_wall_[i].node)) continue;
    for (std::size_t t = wall_start_[i]; t < wall_start_[i + 1]; ++t)
      for (const auto& [col, w] : pressure_columns(wall_terms_[t].node)) sum += wall_term_value_[t] * w * p[col];
  }
  return part_->sum(sum);
}

// In a closed domain the near-wall rows' pressure part s = w^T p (near_wall_pressure_outflow)
// is spread by volume as the boundary's remainder is: the rows other than the level node's are
// A p = b - u s, u_k = V_k / V. With y the solution of A y = b (just solved, in p_) and z that of
// A z = u, z = -x / V with x the volume response (from zero each step: a restart repeats it),
// p = y - s z with s = w^T y / (1 + w^T z) (Sherman-Morrison; lagged by a corrector instead, s
// made the closed square's pressure oscillate at its level node). Returns the pressure
// iterations it took.
template <int D>
int IncompressibleFlow<D>::spread_near_wall_pressure(bool first) {
  int iterations = 0;
  if (first) {
    iterations = solve_volume_response(true);
    response_outflow_ = near_wall_pressure_outflow(volume_response_) / total_volume_;  // -w^T z
  }
  const double s = near_wall_pressure_outflow(p_) / (1 - response_outflow_);
  for (std::size_t k = 0; k < p_.size(); ++k) p_[k] += s * volume_response_[k] / total_volume_;
  return iterations;
}

// A far-field face takes the free stream where it enters (S . U < 0) and is an outlet elsewhere.
template <int D>
bool IncompressibleFlow<D>::boundary_face_given(const typename Mesh::BoundaryFace& e) const {
  const BoundaryCondition<D>& bc = patches_[static_cast<std::size_t>(e.patch)];
  switch (bc.kind) {
    case Kind::Wall:
    case Kind::Inlet: return true;
    case Kind::FarField: return e.area.dot(bc.velocity) < 0;
    case Kind::Overset:  // its nodes are receptors

    default: return false;
  }
}

template <int D>
void IncompressibleFlow<D>::classify_nodes() {
  const std::size_t n = mesh_.nodes();
  velocity_patch_.assign(n, -1);
  pressure_fixed_.assign(n, 0);
  slip_normal_.assign(n, Vector::Zero());
  std::vector<Role> role(n, Role::Interior);
  std::vector<int> role_patch(n, -1), rank(n, -1);
  // The later patch wins among equals: block after block, jmin, jmax, imin, imax (then kmin, kmax).
  auto order = [](int patch) {
    const int side = patch % Mesh::sides;
    return Mesh::sides * (patch / Mesh::sides) + (side < 2 ? side + 2 : side < 4 ? side - 2 : side);
  };
  for (const auto& e : mesh_.boundary_faces()) {
    const BoundaryCondition<D>& bc = patches_[static_cast<std::size_t>(e.patch)];
    const Role r = boundary_face_given(e)           ? Role::Velocity
                   : bc.kind == Kind::Slip          ? Role::Slip
                   : bc.kind == Kind::Overset       ? Role::Interior
                                                    : Role::Outlet;
    const std::size_t k = e.node;
    if (r > role[k] || (r == role[k] && order(e.patch) > rank[k])) role[k] = r, role_patch[k] = e.patch, rank[k] = order(e.patch);
    if (bc.kind == Kind::Slip) slip_normal_[k] += e.area;
  }
  bool any_outlet = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (overset_.role[k] == NodeRole::Hole) {  // in no equation: keeps its values
      pressure_fixed_[k] = 1;
      continue;
    }
    if (role[k] == Role::Velocity) velocity_patch_[k] = role_patch[k];
    if (role[k] == Role::Outlet) {
      pressure_fixed_[k] = 1;
      p_[k] = patches_[static_cast<std::size_t>(role_patch[k])].pressure;
      any_outlet = true;
    }
    slip_normal_[k] = role[k] == Role::Slip ? slip_normal_[k].normalized() : Vector::Zero();
  }
  closed_ = !any_outlet;
  if (closed_) {  // closed domain: the pressure's level is fixed at the first field node
    std::size_t k = 0;
    while (k + 1 < n && !field(k)) ++k;
    pressure_fixed_[k] = 1;
    level_node_ = k;
  }
}

template <int D>
void IncompressibleFlow<D>::apply_velocity_conditions(std::size_t first, std::size_t last, double t) {
  for (std::size_t k = first; k < last; ++k) {
    if (velocity_patch_[k] >= 0) {
      const BoundaryCondition<D>& bc = patches_[static_cast<std::size_t>(velocity_patch_[k])];
      set_velocity(k, bc.velocity_of(mesh_.point(k), t) + (bc.kind == Kind::Wall ? grid_velocity_at(k) : Vector::Zero()));  // Eq. (58)
    }
    else if (!slip_normal_[k].isZero()) set_velocity(k, project(k, velocity_at(k)));
  }
}

// The gradient of velocity component c at a boundary node, with the three-point one-sided
// differences across the boundary (second order, as the wall shear of the forces).
template <int D>
typename IncompressibleFlow<D>::Vector IncompressibleFlow<D>::boundary_gradient(std::size_t c, std::size_t k) const {
  return wall_gradient(vel_[c], k);
}

// The same for any nodal field (the quadratic face fluxes take it of the gradients too).
template <int D>
typename IncompressibleFlow<D>::Vector IncompressibleFlow<D>::wall_gradient(const std::vector<double>& phi, std::size_t k) const {
  Vector g = Vector::Zero();
  for (const auto& [m, w] : mesh_.wall_gradient_stencil(k)) g += w * phi[m];
  return g;
}

// Boundary-face fluxes of nodes [first, last) (their velocities set, the halo's exchanged). An
// inlet's or outlet's face takes the velocity's linear reconstruction at the face's centroid,
// v(node) + grad v . offset, as the faces cut by the boundary do (correct_pressure): where an
// inlet or outlet meets a wall the fluxes of the corner's dual cell then balance for a profile
// that does not vary along the flow (plane Poiseuille stays exact). A wall's face takes the
// wall's velocity (no flux through a wall relative to it; a moving wall's is its grid's).
template <int D>
void IncompressibleFlow<D>::update_boundary_fluxes(std::size_t first, std::size_t last, double t) {
  const auto& faces = mesh_.boundary_faces();
  for (std::size_t e = mesh_.boundary_start(first); e < mesh_.boundary_start(last); ++e) {
    const auto& f = faces[e];
    const BoundaryCondition<D>& bc = patches_[static_cast<std::size_t>(f.patch)];
    if (bc.kind == Kind::Slip) flux_b_[e] = 0;
    else if (bc.kind == Kind::Wall) flux_b_[e] = f.area.dot(bc.velocity_of(mesh_.point(f.node), t) + grid_velocity_at(f.node));
    else {
      Vector v = boundary_face_given(f) ? bc.velocity_of(mesh_.point(f.node), t) : velocity_at(f.node);
      flux_b_[e] = f.area.dot(v);
      for (std::size_t c = 0; c < D; ++c) flux_b_[e] += boundary_gradient(c, f.node).dot(f.moment.col(static_cast<int>(c)));
      if (!quadratic_flux_b_.empty()) flux_b_[e] += quadratic_flux_b_[e];  // an outlet's, with the quadratic face fluxes
    }
  }
}

// This file's members of both instantiations (the class is instantiated in incompressible_flow.cpp).
#define TOWTANK_BOUNDARY_MEMBERS(D)                                                                          \
  template void IncompressibleFlow<D>::find_cut_faces();                                                     \
  template bool IncompressibleFlow<D>::boundary_face_given(const typename Mesh::BoundaryFace&) const;         \
  template void IncompressibleFlow<D>::classify_nodes();                                                     \
  template void IncompressibleFlow<D>::apply_velocity_conditions(std::size_t, std::size_t, double);          \
  template IncompressibleFlow<D>::Vector IncompressibleFlow<D>::boundary_gradient(std::size_t, std::size_t) const; \
  template IncompressibleFlow<D>::Vector IncompressibleFlow<D>::wall_gradient(const std::vector<double>&, std::size_t) const; \
  template std::vector<char> IncompressibleFlow<D>::boundary_nodes_with_inner_faces() const;                         \
  template bool IncompressibleFlow<D>::near_wall_rows_on() const;                                                 \
  template void IncompressibleFlow<D>::find_near_wall_weights();                                                   \
  template void IncompressibleFlow<D>::update_near_wall_correction(const Components&);                             \
  template double IncompressibleFlow<D>::near_wall_pressure_outflow(const std::vector<double>&) const;             \
  template int IncompressibleFlow<D>::spread_near_wall_pressure(bool);                                             \
  template void IncompressibleFlow<D>::update_boundary_fluxes(std::size_t, std::size_t, double);
TOWTANK_BOUNDARY_MEMBERS(2)
TOWTANK_BOUNDARY_MEMBERS(3)
#undef TOWTANK_BOUNDARY_MEMBERS

}  // namespace towtank
