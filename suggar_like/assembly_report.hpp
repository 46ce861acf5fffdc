#pragma once
// What `suggar_like inspect` and `assemble` print: per grid, the counts of field, receptor, hole
// and orphan points, the fringe depth (the fewest receptor layers between a field point and a
// hole along grid lines), the range of the weights and of the donor-to-receptor cell-size ratio.
#include <string>
#include <vector>

#include "shared/domain_connectivity.hpp"

namespace towtank::connectivity {

struct GridReport {
  std::string name;
  std::array<int, 3> dims{};
  std::size_t field = 0, receptors = 0, holes = 0, orphans = 0;
  int fringe_depth = -1;  // -1 when the grid has no field point next to holes
  double weight_min = 0, weight_max = 0;
  double size_ratio_min = 0, size_ratio_max = 0;
  // Chains: receptors whose donor cell puts weight on points that are themselves receptors (their
  // values then come from other receptors, a corrector or an iteration late), and the largest
  // share of a receptor's (trilinear) weight on such points; 1 means no field donor at all.
  std::size_t chained = 0;
  double receptor_weight_max = 0;
};

std::vector<GridReport> report_grids(const DomainConnectivity& dci);
// The share of a receptor's weight on donor points that are receptors; `chained` is set when any
// such point has a weight.
double weight_on_receptors(const DomainConnectivity& dci, const Receptor& rc, bool& chained);
std::string report_table(const std::vector<GridReport>& grids);
std::string report_json(const DomainConnectivity& dci, const std::vector<GridReport>& grids);
// The first `max_listed` orphans, one per line: grid, (i, j, k), world coordinates.
std::string orphan_list(const DomainConnectivity& dci, std::size_t max_listed = 20);

}  // namespace towtank::connectivity
