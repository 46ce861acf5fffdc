#include "suggar_like/assembly_report.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <limits>
#include <sstream>

#include "suggar_like/trilinear_cell.hpp"

namespace towtank::connectivity {
namespace {

// Index distance along grid lines (6 neighbours) from the nearest field point, by a breadth-first
// sweep stopped at `limit`; the fringe depth is the smallest distance at a hole, less one: the
// receptor layers a line from a field point crosses before it reaches a hole.
int fringe_depth(const std::vector<int>& iblank, const std::array<int, 3>& n, int limit = 16) {
  const std::size_t np = iblank.size();
  std::vector<int> dist(np, std::numeric_limits<int>::max());
  std::deque<std::size_t> queue;
  for (std::size_t p = 0; p < np; ++p)
    if (iblank[p] == kField) {
      dist[p] = 0;
      queue.push_back(p);
    }
  int best = std::numeric_limits<int>::max();
  while (!queue.empty()) {
    const std::size_t p = queue.front();
    queue.pop_front();
    if (dist[p] >= limit) continue;
    const int i = int(p % n[0]), j = int((p / n[0]) % n[1]), k = int(p / (std::size_t(n[0]) * n[1]));
    static const int step[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& d : step) {
          const int ii = i + d[0], jj = j + d[1], kk = k + d[2];
          if (ii < 0 || jj < 0 || kk < 0 || ii >= n[0] || jj >= n[1] || kk >= n[2]) continue;
          const std::size_t q = std::size_t(ii) + std::size_t(n[0]) * (std::size_t(jj) + std::size_t(n[1]) * kk);
          if (dist[q] <= dist[p] + 1) continue;
          dist[q] = dist[p] + 1;
          if (iblank[q] == kHole) {
            best = std::min(best, dist[q]);
            continue;
          }
          queue.push_back(q);
        }
  }
  return best == std::numeric_limits<int>::max() ? -1 : best - 1;
}

}  // namespace

double weight_on_receptors(const DomainConnectivity& dci, const Receptor& rc, bool& chained) {
  const std::array<int, 3>& n = dci.dims[std::size_t(rc.donor_grid)];
  const std::vector<int>& donor_iblank = dci.iblank[std::size_t(rc.donor_grid)];
  const int corners = n[2] == 1 ? 4 : 8;
  double share = 0;
  chained = false;
  for (int c = 0; c < corners; ++c) {
    const IJK p = cell_corner(rc.donor, c);
    if (rc.weights[c] != 0 && donor_iblank[std::size_t(p.i) + std::size_t(n[0]) * (std::size_t(p.j) + std::size_t(n[1]) * std::size_t(p.k))] == kReceptor) {
      share += rc.weights[c];
      chained = true;
    }
  }
  return share;
}

std::vector<GridReport> report_grids(const DomainConnectivity& dci) {
  std::vector<GridReport> out(dci.iblank.size());
  for (std::size_t g = 0; g < out.size(); ++g) {
    GridReport& r = out[g];
    r.name = dci.grid_names[g];
    r.dims = dci.dims[g];
    for (int v : dci.iblank[g]) {
      r.field += v == kField;
      r.holes += v == kHole;
    }
    r.fringe_depth = fringe_depth(dci.iblank[g], dci.dims[g]);
    r.weight_min = r.size_ratio_min = std::numeric_limits<double>::infinity();
    r.weight_max = r.size_ratio_max = -std::numeric_limits<double>::infinity();
  }
  for (const Receptor& rc : dci.receptors) {
    GridReport& r = out[std::size_t(rc.grid)];
    ++r.receptors;
    const int corners = r.dims[2] == 1 ? 4 : 8;
    for (int c = 0; c < corners; ++c) {
      r.weight_min = std::min(r.weight_min, rc.weights[c]);
      r.weight_max = std::max(r.weight_max, rc.weights[c]);
    }
    r.size_ratio_min = std::min(r.size_ratio_min, rc.size_ratio);
    r.size_ratio_max = std::max(r.size_ratio_max, rc.size_ratio);
    bool chained = false;
    const double on_receptors = weight_on_receptors(dci, rc, chained);
    r.chained += chained;
    r.receptor_weight_max = std::max(r.receptor_weight_max, on_receptors);
  }
  for (const Orphan& o : dci.orphans) ++out[std::size_t(o.grid)].orphans;
  for (GridReport& r : out)
    if (r.receptors == 0) r.weight_min = r.weight_max = r.size_ratio_min = r.size_ratio_max = 0;
  return out;
}

std::string report_table(const std::vector<GridReport>& grids) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line, "%-4s %-18s %-15s %10s %10s %10s %8s %6s %21s %17s %9s %13s\n", "grid", "name", "points", "field",
                "receptor", "hole", "orphan", "fringe", "weights", "donor/receptor", "chained", "on receptors");
  s << line;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const GridReport& r = grids[g];
    const std::string dims = std::to_string(r.dims[0]) + "x" + std::to_string(r.dims[1]) + "x" + std::to_string(r.dims[2]);
    std::snprintf(line, sizeof line, "%-4zu %-18s %-15s %10zu %10zu %10zu %8zu %6d [%8.4f, %8.4f] [%6.3f, %7.3f] %9zu %13.4f\n", g,
                  r.name.substr(0, 18).c_str(), dims.c_str(), r.field, r.receptors, r.holes, r.orphans, r.fringe_depth,
                  r.weight_min, r.weight_max, r.size_ratio_min, r.size_ratio_max, r.chained, r.receptor_weight_max);
    s << line;
  }
  return s.str();
}

std::string report_json(const DomainConnectivity& dci, const std::vector<GridReport>& grids) {
  std::ostringstream s;
  s.precision(17);
  s << "{\n  \"format\": \"towtank-dci\",\n  \"step\": " << dci.step << ",\n  \"iteration\": " << dci.iteration
    << ",\n  \"receptors\": " << dci.receptors.size() << ",\n  \"orphans\": " << dci.orphans.size()
    << ",\n  \"conformed\": " << (dci.pressure ? "true" : "false") << ",\n  \"grids\": [\n";
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const GridReport& r = grids[g];
    s << "    {\"grid\": " << g << ", \"name\": \"" << r.name << "\", \"dims\": [" << r.dims[0] << ", " << r.dims[1] << ", "
      << r.dims[2] << "], \"field\": " << r.field << ", \"receptors\": " << r.receptors << ", \"holes\": " << r.holes
      << ", \"orphans\": " << r.orphans << ", \"fringe_depth\": " << r.fringe_depth << ", \"weight_min\": " << r.weight_min
      << ", \"weight_max\": " << r.weight_max << ", \"size_ratio_min\": " << r.size_ratio_min
      << ", \"size_ratio_max\": " << r.size_ratio_max << ", \"chained\": " << r.chained
      << ", \"receptor_weight_max\": " << r.receptor_weight_max << "}" << (g + 1 < grids.size() ? "," : "") << "\n";
  }
  s << "  ]\n}\n";
  return s.str();
}

std::string orphan_list(const DomainConnectivity& dci, std::size_t max_listed) {
  std::ostringstream s;
  for (std::size_t o = 0; o < std::min(max_listed, dci.orphans.size()); ++o) {
    const Orphan& p = dci.orphans[o];
    s << "  orphan: grid " << p.grid << " '" << dci.grid_names[std::size_t(p.grid)] << "' (" << p.ijk.i << ", " << p.ijk.j
      << ", " << p.ijk.k << ") at (" << p.x[0] << ", " << p.x[1] << ", " << p.x[2] << ")\n";
  }
  if (dci.orphans.size() > max_listed) s << "  ... and " << dci.orphans.size() - max_listed << " more\n";
  return s.str();
}

}  // namespace towtank::connectivity
