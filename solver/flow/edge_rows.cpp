// The continuity rows of a box's edges and corners with the quadratic face fluxes (known defect 9,
// docs/flow-solver.md). Where two sides with a velocity condition meet, div v = 0 at the edge
// follows from the sides' data, so a truncation of the edge rows is a line source that the
// solution has no room for, answered by a pressure error ~ h^2 log(1/h) about the edge (the 3D
// form of the 2D corner's monopole). With the near-wall rows' treatment of their cut faces the
// edge rows' truncation was O(h^2) of their volume (with the exact velocity on the warped cube,
// the largest 19.3 / 25.0 / 27.1 h^2 on 9^3 / 17^3 / 33^3) and the 3D manufactured solution's
// pressure max order 1.74-1.79. These rows take instead (largest 10.0 / 7.5 / 6.9 h^2, by the
// corners; along the edges mostly below 1 h^2):
// - on each cut face, the flux's quadratic part S . (v_mid - avg(v)) + tr(H_n Q) / 2 (its
//   linear part is find_cut_faces'). v_mid, the velocity at the edge's midpoint, comes from the
//   one-sided cubic along the grid line from the edge node through the face's other end and the
//   next two nodes, where that end has an inner face: the inner faces' Hermite form,
//   -S . d (G_b - G_a) / 8, carries the O(h^2) error of the three-point wall gradients into the
//   row at O(h^2) of its volume, with no opposite face to cancel it (the wall face opposite is
//   exact); the cubic's error is O(h^4). Faces between two edge nodes keep the Hermite form
//   (they come in opposite pairs along the edge);
// - on each velocity-given boundary face but a wall's, its flux's quadratic part about the node,
//   tr(H_n Q_b) / 2: on a slanted side it balances the cut faces' (without it the rows of the
//   warped cube's slanted edges were off by O(h) of their volume).
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

namespace {
// The node after `to` on the grid line from `from` through `to`: its edge neighbour most nearly
// in line (within 60 degrees), or npos.
template <int D>
std::size_t next_on_line(const DualMesh<D>& mesh, std::size_t from, std::size_t to) {
  const auto dir = (mesh.point(to) - mesh.point(from)).normalized().eval();
  double best = 0.5;
  std::size_t next = SparseMatrix::npos;
  for (const auto& m : mesh.neighbours(to)) {
    const double c = m.offset.normalized().dot(dir);
    if (c > best) best = c, next = m.node;
  }
  return next;
}

// Lagrange weights at arc length `at` of the cubic through the points at arc lengths s.
std::array<double, 4> cubic_weights(const std::array<double, 4>& s, double at) {
  std::array<double, 4> l{};
  for (std::size_t q = 0; q < 4; ++q) {
    l[q] = 1;
    for (std::size_t r = 0; r < 4; ++r)
      if (r != q) l[q] *= (at - s[r]) / (s[q] - s[r]);
  }
  return l;
}
}  // namespace

template <int D>
void IncompressibleFlow<D>::find_edge_rows() {
  const std::size_t n = mesh_.nodes();
  edge_row_.assign(n, 0);
  edge_faces_.clear();
  if (!quadratic_fluxes_on_ || !near_wall_rows_on()) return;
  auto outlet = [&](std::size_t k) { return velocity_patch_[k] < 0 && slip_normal_[k].isZero(); };
  for (std::size_t k = part_->first(); k < part_->last(); ++k)
    edge_row_[k] = mesh_.on_boundary(k) && !has_inner_face_[k] && velocity_patch_[k] >= 0;
  for (std::size_t f : local_faces_) {
    const auto& face = mesh_.faces()[f];
    if (!mesh_.on_boundary(face.a) || !mesh_.on_boundary(face.b) || outlet(face.a) || outlet(face.b) || !(edge_row_[face.a] || edge_row_[face.b])) continue;
    EdgeFace e{f, {}};
    if (has_inner_face_[face.a] != has_inner_face_[face.b]) {
      const std::size_t w = has_inner_face_[face.a] ? face.b : face.a, b = w == face.a ? face.b : face.a;
      std::array<std::size_t, 4> line{w, b, SparseMatrix::npos, SparseMatrix::npos};
      for (std::size_t q = 2; q < 4 && line[q - 1] != SparseMatrix::npos; ++q) line[q] = next_on_line(mesh_, line[q - 2], line[q - 1]);
      if (line[3] != SparseMatrix::npos) {
        std::array<double, 4> s{0, 0, 0, 0};
        for (std::size_t q = 1; q < 4; ++q) s[q] = s[q - 1] + (mesh_.point(line[q]) - mesh_.point(line[q - 1])).norm();
        const std::array<double, 4> l = cubic_weights(s, s[1] / 2);
        for (std::size_t q = 0; q < 4; ++q) e.line.push_back({line[q], l[q]});
      }
    }
    edge_faces_.push_back(std::move(e));
  }
}

template void IncompressibleFlow<2>::find_edge_rows();
template void IncompressibleFlow<3>::find_edge_rows();

}  // namespace towtank
