// Moving grids: DualMesh::place, the rigid placement of each block (dual_mesh.hpp). A rigid
// motion x -> R x + t carries the median-dual geometry exactly: the dual cells' pieces are
// built from the blocks' points by affine combinations (midpoints, centroids) and cross
// products, all of which commute with it, so placing the geometry equals building the mesh again
// from the moved blocks, without the cost and without changing any node, face or stencil index.
#include <stdexcept>

#include "solver/mesh/dual_mesh.hpp"

namespace towtank {

template <int D>
struct DualMesh<D>::Reference {
  std::vector<Vector> x;
  std::vector<Face> faces;
  std::vector<BoundaryFace> boundary;
  std::vector<std::vector<Neighbour>> neighbours;
  std::vector<Vector> grad_weight;
  std::unordered_map<std::size_t, Stencil> wall_stencils;
  std::vector<std::vector<Vector>> block_x;
};

namespace {

// The transform's planar part (D = 2: a rotation about z and the in-plane translation).
template <int D>
std::pair<Eigen::Matrix<double, D, D>, Eigen::Matrix<double, D, 1>> planar_part(const RigidTransform& t, int block, const std::string& name) {
  if constexpr (D == 2) {
    const Eigen::Matrix3d& r = t.rotation;
    if (std::abs(r(0, 2)) + std::abs(r(1, 2)) + std::abs(r(2, 0)) + std::abs(r(2, 1)) > 1e-12 || std::abs(r(2, 2) - 1) > 1e-12)
      throw std::invalid_argument("DualMesh::place: block " + std::to_string(block) + " ('" + name +
                                  "') of a planar mesh would turn out of the plane; planar grids rotate about z only");
    return {r.template topLeftCorner<2, 2>(), t.translation.template head<2>()};
  } else {
    (void)block, (void)name;
    return {t.rotation, t.translation};
  }
}

}  // namespace

template <int D>
const RigidTransform& DualMesh<D>::placement(int b) const {
  static const RigidTransform identity;
  return placement_.empty() ? identity : placement_[static_cast<std::size_t>(b)];
}

template <int D>
void DualMesh<D>::place(const std::vector<RigidTransform>& placement) {
  if (placement.size() != blocks_.size())
    throw std::invalid_argument("DualMesh::place: " + std::to_string(placement.size()) + " placements for " + std::to_string(blocks_.size()) + " blocks");
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    if (!periods_.empty() && !placement[b].is_approx(RigidTransform::identity(), 0))
      throw std::invalid_argument("DualMesh::place: block '" + blocks_[b].name + "' of a periodic mesh cannot move");
    for (std::size_t q = 0; q < blocks_[b].node.size(); ++q) {
      const auto owner = static_cast<std::size_t>(owner_block_[blocks_[b].node[q]]);
      if (owner != b && !placement[owner].is_approx(placement[b], 0))
        throw std::invalid_argument("DualMesh::place: blocks '" + blocks_[owner].name + "' and '" + blocks_[b].name +
                                    "' share nodes, so they must move together (the same placement)");
    }
  }
  if (!reference_) {
    auto r = std::make_shared<Reference>();
    r->x = x_, r->faces = faces_, r->boundary = boundary_, r->neighbours = neighbours_, r->grad_weight = grad_weight_, r->wall_stencils = wall_stencils_;
    for (const BlockNodes& bn : blocks_) r->block_x.push_back(bn.x);
    reference_ = std::move(r);
  }
  std::vector<Matrix> rot;
  std::vector<Vector> shift;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const auto [r, t] = planar_part<D>(placement[b], static_cast<int>(b), blocks_[b].name);
    rot.push_back(r), shift.push_back(t);
  }
  const Reference& ref = *reference_;
  auto block_of = [&](std::size_t n) { return static_cast<std::size_t>(owner_block_[n]); };
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    for (std::size_t q = 0; q < blocks_[b].x.size(); ++q) blocks_[b].x[q] = rot[b] * ref.block_x[b][q] + shift[b];
  for (std::size_t n = 0; n < x_.size(); ++n) {
    const std::size_t b = block_of(n);
    x_[n] = rot[b] * ref.x[n] + shift[b];
    for (std::size_t m = 0; m < neighbours_[n].size(); ++m) neighbours_[n][m].offset = rot[b] * ref.neighbours[n][m].offset;
    for (std::size_t e = grad_start_[n]; e < grad_start_[n + 1]; ++e) grad_weight_[e] = rot[b] * ref.grad_weight[e];
  }
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face& r = ref.faces[f];
    const Matrix& q = rot[block_of(r.a)];
    faces_[f].area = q * r.area;
    faces_[f].midpoint = q * r.midpoint + shift[block_of(r.a)];
    faces_[f].edge = q * r.edge;
    faces_[f].moment = q * r.moment * q.transpose();
    faces_[f].second_moment = q * r.second_moment * q.transpose();
  }
  for (std::size_t e = 0; e < boundary_.size(); ++e) {
    const Matrix& q = rot[block_of(boundary_[e].node)];
    boundary_[e].area = q * ref.boundary[e].area;
    boundary_[e].moment = q * ref.boundary[e].moment * q.transpose();
    boundary_[e].second_moment = q * ref.boundary[e].second_moment * q.transpose();
  }
  for (auto& [n, stencil] : wall_stencils_) {
    const Stencil& r = ref.wall_stencils.at(n);
    for (std::size_t m = 0; m < stencil.size(); ++m) stencil[m].second = rot[block_of(n)] * r[m].second;
  }
  placement_ = placement;
}

template void DualMesh<2>::place(const std::vector<RigidTransform>&);
template void DualMesh<3>::place(const std::vector<RigidTransform>&);
template const RigidTransform& DualMesh<2>::placement(int) const;
template const RigidTransform& DualMesh<3>::placement(int) const;

}  // namespace towtank
