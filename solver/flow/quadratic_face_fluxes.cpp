// The continuity's face fluxes exact for quadratic velocity fields (FlowOptions::
// quadratic_face_fluxes; docs/flow-solver.md, known defect 9). With v(x) = v(m) + G (x - m)
// + (x - m)^T H (x - m) / 2 about the edge midpoint m, a face's flux is
//   S . v(m) + sum_c G_c . M.col(c) + tr(H_n Q) / 2,   H_n = sum_c n_c H_c,
// with its first and second moments M and Q about m (DualMesh::Face). S . avg(v) misses
// S . (v(m) - avg(v)) = -S . (d^T H d) / 8 and the two moment terms. From the node gradients
// (the three-point wall gradients at boundary nodes, second order) the edge's part is
// -S . (d . (G_b - G_a)) / 8, and H the gradients' gradients (symmetrised).
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

namespace {
template <int D>
using Hessian = Eigen::Matrix<double, D, D>;
}  // namespace

// quadratic_flux_[f] for the local faces not cut by the boundary (a cut face's linear part is
// find_cut_faces'), from the latest velocity vel_.
template <int D>
void IncompressibleFlow<D>::update_quadratic_fluxes() {
  const std::size_t n = mesh_.nodes();
  const auto& near = part_->near();
  // Gradients G_c and their gradients, each entry a field: grad[c * D + r] = (G_c)_r.
  auto gradients = [&](const std::vector<double>& phi, std::vector<double>* out) {
    std::vector<Vector> g;
    mesh_.gradient(phi, near, g);
    for (std::size_t k : near)
      if (mesh_.on_boundary(k)) g[k] = wall_gradient(phi, k);
    for (std::size_t r = 0; r < D; ++r) {
      out[r].assign(n, 0.0);
      for (std::size_t k : near) out[r][k] = g[k][static_cast<int>(r)];
      part_->exchange(out[r]);
    }
  };
  std::array<std::vector<double>, D * D> grad;
  std::array<std::vector<double>, D * D * D> hess;
  for (std::size_t c = 0; c < D; ++c) gradients(vel_[c], &grad[c * D]);
  for (std::size_t e = 0; e < D * D; ++e) gradients(grad[e], &hess[e * D]);
  auto gradient_at = [&](std::size_t c, std::size_t k) {
    Vector g;
    for (std::size_t r = 0; r < D; ++r) g[static_cast<int>(r)] = grad[c * D + r][k];
    return g;
  };
  auto hessian_at = [&](std::size_t c, std::size_t k) {
    Hessian<D> h;
    for (std::size_t r = 0; r < D; ++r)
      for (std::size_t s = 0; s < D; ++s) h(static_cast<int>(r), static_cast<int>(s)) = hess[(c * D + r) * D + s][k];
    return Hessian<D>(0.5 * (h + h.transpose()));
  };
  // tr(H_n Q) / 2 of a face (H_n from its ends' Hessians) and of a boundary face (its node's).
  auto face_extent = [&](const auto& face) {
    const Vector normal = face.area.normalized();
    Hessian<D> h_normal = Hessian<D>::Zero();
    for (std::size_t c = 0; c < D; ++c) h_normal += normal[static_cast<int>(c)] * 0.5 * (hessian_at(c, face.a) + hessian_at(c, face.b));
    return 0.5 * (h_normal * face.second_moment).trace();
  };
  auto boundary_extent = [&](const auto& b) {
    const Vector normal = b.area.normalized();
    Hessian<D> h_normal = Hessian<D>::Zero();
    for (std::size_t c = 0; c < D; ++c) h_normal += normal[static_cast<int>(c)] * hessian_at(c, b.node);
    return 0.5 * (h_normal * b.second_moment).trace();
  };
  quadratic_flux_.assign(mesh_.faces().size(), 0.0);
  for (std::size_t f : local_faces_) {
    const auto& face = mesh_.faces()[f];
    if (mesh_.on_boundary(face.a) && mesh_.on_boundary(face.b)) continue;
    double flux = face_extent(face);
    for (std::size_t c = 0; c < D; ++c) {
      const int ci = static_cast<int>(c);
      const Vector ga = gradient_at(c, face.a), gb = gradient_at(c, face.b);
      flux += -face.area[ci] * face.edge.dot(gb - ga) / 8 + (0.5 * (ga + gb)).dot(face.moment.col(ci));
    }
    quadratic_flux_[f] = flux;
  }
  update_edge_rows_quadratic(gradient_at, face_extent, boundary_extent);
  // An outlet's boundary face carries out what its inner faces bring in (its momentum convects
  // with both): its flux's quadratic part about the node, tr(H_n Q) / 2 (update_boundary_fluxes).
  // Without it plane Poiseuille flow was not exact at the outlet (u off by 5e-4 on 33 x 9).
  // Velocity-given faces keep theirs out: their rows take the near-wall correction instead.
  // Only where the node has an inner face (to an inside node), whose quadratic part it balances:
  // an outlet's edges and corners have cut faces only, which keep their linear part.
  const auto& boundary = mesh_.boundary_faces();
  quadratic_flux_b_.assign(boundary.size(), 0.0);
  for (std::size_t e = 0; e < boundary.size(); ++e) {
    const auto& b = boundary[e];
    const BoundaryKind kind = patches_[static_cast<std::size_t>(b.patch)].kind;
    if (kind == BoundaryKind::Wall || kind == BoundaryKind::Slip || boundary_face_given(b) || !part_->owns(b.node) || !has_inner_face_[b.node]) continue;
    quadratic_flux_b_[e] = boundary_extent(b);
  }
}

// edge_row_quadratic_ of the edge rows (find_edge_rows, edge_rows.cpp): their cut faces'
// quadratic parts (the cubic along the grid line for v_mid where there is one) and their
// velocity-given boundary faces' but a wall's, tr(H_n Q_b) / 2 about the node.
template <int D>
template <class Gradient, class FaceExtent, class BoundaryExtent>
void IncompressibleFlow<D>::update_edge_rows_quadratic(const Gradient& gradient_at, const FaceExtent& face_extent, const BoundaryExtent& boundary_extent) {
  edge_row_quadratic_.assign(mesh_.nodes(), 0.0);
  for (const EdgeFace& e : edge_faces_) {
    const auto& face = mesh_.faces()[e.face];
    // The cubic's weights give v at sum_m l_m x_m, O(h^2) off the midpoint where the line curves
    // (taken where the nodes are now: the weights hold for rigidly moving blocks).
    Vector line_point = Vector::Zero();
    for (const auto& [m, l] : e.line) line_point += l * mesh_.point(m);
    double flux = face_extent(face);
    for (std::size_t c = 0; c < D; ++c) {
      const int ci = static_cast<int>(c);
      const Vector ga = gradient_at(c, face.a), gb = gradient_at(c, face.b);
      if (e.line.empty()) flux -= face.area[ci] * face.edge.dot(gb - ga) / 8;
      else {
        double v_mid = (0.5 * (ga + gb)).dot(face.midpoint - line_point);
        for (const auto& [m, l] : e.line) v_mid += l * vel_[c][m];
        flux += face.area[ci] * (v_mid - 0.5 * (vel_[c][face.a] + vel_[c][face.b]));
      }
    }
    if (edge_row_[face.a]) edge_row_quadratic_[face.a] += flux;
    if (edge_row_[face.b]) edge_row_quadratic_[face.b] -= flux;
  }
  const auto& boundary = mesh_.boundary_faces();
  for (std::size_t k = part_->first(); k < part_->last(); ++k) {
    if (!edge_row_[k]) continue;
    for (std::size_t i = mesh_.boundary_start(k); i < mesh_.boundary_start(k + 1); ++i) {
      const auto& b = boundary[i];
      const BoundaryKind kind = patches_[static_cast<std::size_t>(b.patch)].kind;
      if (kind != BoundaryKind::Wall && kind != BoundaryKind::Slip) edge_row_quadratic_[k] += boundary_extent(b);
    }
  }
}

// Adds quadratic_flux_ to the faces' velocity fluxes (and takes it off the near-wall rows).
template <int D>
void IncompressibleFlow<D>::add_quadratic_fluxes(std::vector<double>& predicted) {
  update_quadratic_fluxes();
  for (std::size_t f : local_faces_) predicted[f] += quadratic_flux_[f];
  take_quadratic_fluxes_off_wall_rows();
}

// A boundary node with a near-wall row (find_near_wall_weights) keeps that row's own version of
// the edge and first-moment parts along its inner faces, from its boundary gradient: its row does
// not take the face's (the inside node's does), through near_wall_correction_, which a closed
// domain spreads with the rest of the boundary's remainder. After update_near_wall_correction,
// in the solve and in the step's continuity report alike (the report once left this out: a
// residual of 0.19 per unit volume at the cylinder's front stagnation point, whose rows held to
// 1e-10).
template <int D>
void IncompressibleFlow<D>::take_quadratic_fluxes_off_wall_rows() {
  std::vector<char> wall_row(mesh_.nodes(), 0);
  for (const NearWall& row : near_wall_) wall_row[row.node] = 1;
  for (std::size_t f : local_faces_) {
    const auto& face = mesh_.faces()[f];
    if (wall_row[face.a]) near_wall_correction_[face.a] -= quadratic_flux_[f];
    if (wall_row[face.b]) near_wall_correction_[face.b] += quadratic_flux_[f];
  }
  for (std::size_t k = part_->first(); k < part_->last(); ++k) near_wall_correction_[k] += edge_row_quadratic_[k];
}

#define TOWTANK_QUADRATIC_MEMBERS(D)                               \
  template void IncompressibleFlow<D>::update_quadratic_fluxes(); \
  template void IncompressibleFlow<D>::add_quadratic_fluxes(std::vector<double>&); \
  template void IncompressibleFlow<D>::take_quadratic_fluxes_off_wall_rows();
TOWTANK_QUADRATIC_MEMBERS(2)
TOWTANK_QUADRATIC_MEMBERS(3)
#undef TOWTANK_QUADRATIC_MEMBERS

}  // namespace towtank
