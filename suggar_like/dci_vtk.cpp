#include "suggar_like/dci_vtk.hpp"

#include "shared/vtk_writer.hpp"

namespace towtank::connectivity {

std::filesystem::path write_dci_vtk(const std::filesystem::path& dir, const std::string& name, const Assembly& assembly,
                                    const DomainConnectivity& dci) {
  std::vector<StructuredBlock> blocks;
  std::vector<std::vector<VtkPointField>> fields;
  for (std::size_t g = 0; g < assembly.grids.size(); ++g) {
    StructuredBlock b = assembly.grids[g].block;
    for (std::size_t n = 0; n < b.point_count(); ++n) {
      const Eigen::Vector3d x = dci.transforms[g].apply(b.point(n));
      b.x()[n] = x[0];
      b.y()[n] = x[1];
      b.z()[n] = x[2];
    }
    b.set_iblank(dci.iblank[g]);
    fields.push_back({{"orphan", 1, std::vector<double>(b.point_count(), 0.0)},
                      {"donor_grid", 1, std::vector<double>(b.point_count(), -1.0)}});
    blocks.push_back(std::move(b));
  }
  for (const Receptor& r : dci.receptors)
    fields[std::size_t(r.grid)][1].values[blocks[std::size_t(r.grid)].index(r.ijk.i, r.ijk.j, r.ijk.k)] = r.donor_grid;
  for (const Orphan& o : dci.orphans)
    fields[std::size_t(o.grid)][0].values[blocks[std::size_t(o.grid)].index(o.ijk.i, o.ijk.j, o.ijk.k)] = 1;
  return write_vtk_multiblock(dir, name, blocks, fields);
}

}  // namespace towtank::connectivity
