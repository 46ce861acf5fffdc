#pragma once
// The domain connectivity information (DCI) of one assembly: per grid point field / hole /
// receptor, and per receptor its donor cell and weights. Written to and read from HDF5 in the
// layout of docs/dci-format.md. Both processes use it: suggar_like writes it, towtank reads it.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shared/rigid_transform.hpp"
#include "shared/structured_block.hpp"

namespace towtank::connectivity {

// Trilinear weights in the corner order of ARCHITECTURE.md (suggar_like/trilinear_cell.hpp).
using CellWeights = std::array<double, 8>;

enum : int { kHole = 0, kField = 1, kReceptor = -1 };

struct Receptor {
  int grid = 0;
  IJK ijk;
  int donor_grid = 0;
  IJK donor;  // lower corner of the donor cell
  CellWeights weights{};
  double size_ratio = 1;  // donor cell volume / the receptor's own cell volume
};

struct Orphan {
  int grid = 0;
  IJK ijk;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // world coordinates
};

// Free-surface donor conformation (Eqs. 53-55), per receptor: the pressure weights (zero at air
// corners) and the interface term sum(w_int z_int), so p_r = sum(w_d p_d) + interface_z / Fr^2.
struct ConformedPressure {
  std::vector<CellWeights> weights;
  std::vector<double> interface_z;
  std::vector<std::uint8_t> conformed;  // 1 where the donor cell was deformed
};

struct DomainConnectivity {
  long long step = 0, iteration = 0;
  std::vector<std::string> grid_names;
  std::vector<std::array<int, 3>> dims;
  std::vector<std::vector<int>> iblank;  // per grid, Plot3D order; 1 field, 0 hole, -1 receptor
  std::vector<RigidTransform> transforms;
  std::vector<Receptor> receptors;  // by grid, then by point index
  std::vector<Orphan> orphans;      // receptors without a valid donor (iblank -1, not in receptors)
  std::optional<ConformedPressure> pressure;
};

// Atomic: written to OUT.tmp.<pid>, then renamed over OUT.
void write_dci(const std::filesystem::path& file, const DomainConnectivity& dci);
// InputError naming the file and what is missing or inconsistent.
DomainConnectivity read_dci(const std::filesystem::path& file);

}  // namespace towtank::connectivity
