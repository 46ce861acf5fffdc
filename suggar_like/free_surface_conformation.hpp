#pragma once
// Free-surface donor conformation, the seed paper's Eqs. (53)-(55).
//
// A water receptor P (phi_P > 0) whose donor cell has corners d in air (phi_d < 0) would take its
// pressure from air points, where the single-phase solver has no pressure. Each air corner is
// moved to the interface point on the line P-d,
//   eta = phi_d / (phi_d - phi_P),   r_int = eta r_P + (1 - eta) r_d,                  (53)-(54)
// where the level set, linear along the line, vanishes; the cell is deformed to the moved corners
// and the receptor's weights recomputed in it (Newton on the deformed trilinear map). Interface
// points carry the known pressure p_int = z_int / Fr^2 (55), so
//   p_P = sum(w_d p_d over water corners) + (sum w_int z_int) / Fr^2,
// and the pressure weights are zero at the air corners. z is the vertical (y for a planar assembly).
// A receptor whose deformed cell no longer contains it keeps its plain weights and is counted.
#include <vector>

#include "suggar_like/connectivity_engine.hpp"
#include "shared/domain_connectivity.hpp"

namespace towtank::connectivity {

struct ConformationStats {
  std::size_t conformed = 0;
  std::size_t not_conformable = 0;
};

// `phi[g]` is the level set at the points of grid g (Plot3D order). Fills dci.pressure.
ConformationStats conform_free_surface(const Assembly& assembly, DomainConnectivity& dci,
                                       const std::vector<std::vector<double>>& phi);

}  // namespace towtank::connectivity
