#include "solver/overset/overlapping_walls.hpp"

#include "suggar_like/wall_weights.hpp"

namespace towtank::overset {

template <int D>
OverlappingWalls overlapping_walls(const connectivity::Assembly& assembly, const DualMesh<D>& mesh, const std::vector<NodeRole>* role) {
  std::vector<std::vector<bool>> holes;
  if (role)
    for (int b = 0; b < mesh.block_count(); ++b) {
      const StructuredBlock& block = assembly.grids[static_cast<std::size_t>(b)].block;
      std::vector<bool>& h = holes.emplace_back(block.point_count(), false);
      for (int k = 0; k < block.nk(); ++k)
        for (int j = 0; j < block.nj(); ++j)
          for (int i = 0; i < block.ni(); ++i) h[block.index(i, j, k)] = (*role)[mesh.node(b, i, j, k)] == NodeRole::Hole;
    }
  const connectivity::WallWeights w = connectivity::wall_weights(assembly, 16, role ? &holes : nullptr);
  OverlappingWalls out;
  out.overlapped = w.overlapped;
  if (w.overlapped.empty()) return out;
  out.face_weight.assign(mesh.boundary_faces().size(), 1.0);
  constexpr int sides = 2 * D;
  for (int b = 0; b < mesh.block_count(); ++b)
    for (int f = 0; f < sides; ++f) {
      if (w.weight[static_cast<std::size_t>(b)][static_cast<std::size_t>(f)].empty()) continue;
      const int d = f / 2;
      const std::array<int, 3> n{mesh.ni(b), mesh.nj(b), D == 3 ? mesh.nk(b) : 1};
      std::array<int, 3> p{};
      p[static_cast<std::size_t>(d)] = f % 2 ? n[static_cast<std::size_t>(d)] - 1 : 0;
      const int d1 = d == 0 ? 1 : 0, d2 = d == 2 ? 1 : 2;
      for (int c = 0; c < n[static_cast<std::size_t>(d2)]; ++c)
        for (int a = 0; a < n[static_cast<std::size_t>(d1)]; ++a) {
          p[static_cast<std::size_t>(d1)] = a, p[static_cast<std::size_t>(d2)] = c;
          const std::size_t node = mesh.node(b, p[0], p[1], p[2]);
          const double weight = w.at(static_cast<std::size_t>(b), f, p[0], p[1], p[2]);
          for (std::size_t e = mesh.boundary_start(node); e < mesh.boundary_start(node + 1); ++e)
            if (mesh.boundary_faces()[e].patch == sides * b + f) out.face_weight[e] = weight;
        }
    }
  return out;
}

template OverlappingWalls overlapping_walls<2>(const connectivity::Assembly&, const DualMesh<2>&, const std::vector<NodeRole>*);
template OverlappingWalls overlapping_walls<3>(const connectivity::Assembly&, const DualMesh<3>&, const std::vector<NodeRole>*);

}  // namespace towtank::overset
