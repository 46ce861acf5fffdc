#include "suggar_like/free_surface_conformation.hpp"

#include "shared/error.hpp"

namespace towtank::connectivity {

ConformationStats conform_free_surface(const Assembly& assembly, DomainConnectivity& dci,
                                       const std::vector<std::vector<double>>& phi) {
  if (phi.size() != assembly.grids.size())
    throw InputError("free-surface conformation: level set for " + std::to_string(phi.size()) + " grids, the assembly has " +
                     std::to_string(assembly.grids.size()));
  for (std::size_t g = 0; g < phi.size(); ++g)
    if (phi[g].size() != assembly.grids[g].block.point_count())
      throw InputError("free-surface conformation: the level set of grid " + std::to_string(g) + " has " +
                       std::to_string(phi[g].size()) + " values for " + std::to_string(assembly.grids[g].block.point_count()) +
                       " points");
  const bool planar = assembly.grids.front().block.is_planar();
  const int vertical = planar ? 1 : 2;
  const int corners = planar ? 4 : 8;
  ConformationStats stats;
  ConformedPressure p;
  for (const Receptor& r : dci.receptors) {
    const StructuredBlock& rb = assembly.grids[r.grid].block;
    const StructuredBlock& db = assembly.grids[r.donor_grid].block;
    const RigidTransform& tr = dci.transforms[r.grid];
    const RigidTransform& td = dci.transforms[r.donor_grid];
    const double phi_p = phi[r.grid][rb.index(r.ijk.i, r.ijk.j, r.ijk.k)];
    CellCorners cell;
    cell.planar = planar;
    std::array<bool, 8> air{};
    std::array<double, 8> z_int{};
    bool any_air = false;
    const Eigen::Vector3d xp = tr.apply(rb.point(r.ijk.i, r.ijk.j, r.ijk.k));
    for (int c = 0; c < corners; ++c) {
      const auto [i, j, k] = cell_corner(r.donor, c);
      const Eigen::Vector3d xd = td.apply(db.point(i, j, k));
      const double phi_d = phi[r.donor_grid][db.index(i, j, k)];
      cell.x[c] = xd;
      if (phi_p > 0 && phi_d < 0) {
        const double eta = phi_d / (phi_d - phi_p);  // (53)
        cell.x[c] = eta * xp + (1 - eta) * xd;       // (54)
        z_int[c] = cell.x[c][vertical];
        air[c] = any_air = true;
      }
    }
    CellWeights w = r.weights;
    double interface_z = 0;
    std::uint8_t conformed = 0;
    if (any_air) {
      const Inversion inv = invert_trilinear(cell, xp);
      if (inv.converged && inside_unit_cell(inv.xi, planar, 1e-9)) {
        w = trilinear_weights(inv.xi, planar);
        for (int c = 0; c < corners; ++c)
          if (air[c]) {
            interface_z += w[c] * z_int[c];  // (55): p_int = z_int / Fr^2
            w[c] = 0;
          }
        conformed = 1;
        ++stats.conformed;
      } else {
        ++stats.not_conformable;
      }
    }
    p.weights.push_back(w);
    p.interface_z.push_back(interface_z);
    p.conformed.push_back(conformed);
  }
  dci.pressure = std::move(p);
  return stats;
}

}  // namespace towtank::connectivity
