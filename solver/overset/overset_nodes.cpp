#include "solver/overset/overset_nodes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "shared/error.hpp"

namespace towtank {

std::size_t OversetNodes::count(NodeRole r) const { return static_cast<std::size_t>(std::count(role.begin(), role.end(), r)); }

OversetNodes OversetNodes::all_field(std::size_t nodes) {
  OversetNodes o;
  o.role.assign(nodes, NodeRole::Field);
  return o;
}

namespace {

std::string point_text(const IJK& p, bool planar) {
  return planar ? "(i, j) = (" + std::to_string(p.i) + ", " + std::to_string(p.j) + ")"
                : "(i, j, k) = (" + std::to_string(p.i) + ", " + std::to_string(p.j) + ", " + std::to_string(p.k) + ")";
}

// The mesh block of each DCI grid (by name; same dimensions).
template <int D>
std::vector<int> blocks_of_grids(const DualMesh<D>& mesh, const connectivity::DomainConnectivity& dci, const std::string& source) {
  std::vector<int> block(dci.grid_names.size(), -1);
  for (std::size_t g = 0; g < dci.grid_names.size(); ++g) {
    for (int b = 0; b < mesh.block_count(); ++b)
      if (mesh.block_name(b) == dci.grid_names[g]) block[g] = b;
    if (block[g] < 0) throw InputError(source + ": the connectivity's grid '" + dci.grid_names[g] + "' is not a block of the flow's mesh");
    const int b = block[g];
    const std::array<int, 3> n{mesh.ni(b), mesh.nj(b), mesh.nk(b)};
    if (dci.dims[g] != n)
      throw InputError(source + ": grid '" + dci.grid_names[g] + "' is " + std::to_string(dci.dims[g][0]) + " x " + std::to_string(dci.dims[g][1]) + " x " +
                       std::to_string(dci.dims[g][2]) + " in the connectivity but " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
                       std::to_string(n[2]) + " in the mesh (a connectivity of another grid?)");
  }
  if (static_cast<int>(dci.grid_names.size()) != mesh.block_count())
    throw InputError(source + ": the connectivity has " + std::to_string(dci.grid_names.size()) + " grids, the flow's mesh " +
                     std::to_string(mesh.block_count()) + " blocks; every block must be a grid of the assembly");
  return block;
}

using Donors = std::vector<std::pair<std::size_t, double>>;

void add_donor(Donors& d, std::size_t m, double w) {
  auto it = std::find_if(d.begin(), d.end(), [m](const auto& e) { return e.first == m; });
  if (it == d.end()) d.push_back({m, w});
  else it->second += w;
}

// Quadratic donors: Lagrange weights over three points per direction of the donor grid, at the
// receptor's parameters in its donor cell (recovered from the trilinear weights: xi = sum of the
// weights of the corners with c & 1, and so on), the three points on the side of the cell nearer
// the receptor. Across an O-grid seam the index wraps. Empty where the block has fewer than three
// points in a direction or the stencil would reach a hole: the trilinear weights are kept there.
template <int D>
Donors quadratic_donors(const DualMesh<D>& mesh, int b, const connectivity::Receptor& r, const std::vector<int>& strength) {
  const int dims[3] = {mesh.ni(b), mesh.nj(b), mesh.nk(b)};
  const int cell[3] = {r.donor.i, r.donor.j, r.donor.k};
  std::array<std::array<int, 3>, 3> index{};    // per direction, the three grid indices
  std::array<std::array<double, 3>, 3> weight{};  // and their Lagrange weights
  for (int d = 0; d < D; ++d) {
    double t = 0;
    for (int c = 0; c < 8; ++c)
      if ((c >> d) & 1) t += r.weights[static_cast<std::size_t>(c)];
    const int n = dims[d];
    if (n < 3) return {};
    const bool seam = d == 1 && mesh.node(b, 0, 0, 0) == mesh.node(b, 0, n - 1, 0);
    int first = t < 0.5 ? cell[d] - 1 : cell[d];
    if (!seam) first = std::clamp(first, 0, n - 3);
    const double s = t + cell[d] - first;  // the receptor's coordinate over points first .. first+2
    weight[static_cast<std::size_t>(d)] = {(s - 1) * (s - 2) / 2, -s * (s - 2), s * (s - 1) / 2};
    for (int q = 0; q < 3; ++q) index[static_cast<std::size_t>(d)][static_cast<std::size_t>(q)] = seam ? ((first + q) % (n - 1) + (n - 1)) % (n - 1) : first + q;
  }
  Donors out;
  const int nk = D == 3 ? 3 : 1;
  for (int qk = 0; qk < nk; ++qk)
    for (int qj = 0; qj < 3; ++qj)
      for (int qi = 0; qi < 3; ++qi) {
        const auto at = [&](int d, int q) { return index[static_cast<std::size_t>(d)][static_cast<std::size_t>(q)]; };
        const auto w = [&](int d, int q) { return weight[static_cast<std::size_t>(d)][static_cast<std::size_t>(q)]; };
        const std::size_t m = mesh.node(b, at(0, qi), at(1, qj), D == 3 ? at(2, qk) : 0);
        if (strength[m] == 0) return {};
        add_donor(out, m, w(0, qi) * w(1, qj) * (D == 3 ? w(2, qk) : 1.0));
      }
  return out;
}

}  // namespace

template <int D>
OversetNodes overset_nodes(const DualMesh<D>& mesh, const connectivity::DomainConnectivity& dci, const std::string& source, bool accept_orphans,
                           DonorOrder order) {
  const std::vector<int> block = blocks_of_grids(mesh, dci, source);
  const bool planar = D == 2;
  if (!dci.orphans.empty() && !accept_orphans) {
    std::ostringstream text;
    text << source << ": " << dci.orphans.size() << " orphan point(s), receptors that no other grid can serve; the first: ";
    const connectivity::Orphan& o = dci.orphans.front();
    text << "grid '" << dci.grid_names[static_cast<std::size_t>(o.grid)] << "' point " << point_text(o.ijk, planar) << " at (" << o.x.x() << ", "
         << o.x.y() << ", " << o.x.z() << "). Widen the overlap of the grids there (or refine the donor grid), or set accept_orphans in the assembly "
         << "to keep their values fixed";
    throw InputError(text.str());
  }
  // Per node, the strongest role of its block points: receptor, field, hole.
  const std::size_t n = mesh.nodes();
  std::vector<int> strength(n, -1);  // 0 hole, 1 field, 2 receptor
  for (std::size_t g = 0; g < block.size(); ++g) {
    const int b = block[g];
    const auto& iblank = dci.iblank[g];
    std::size_t q = 0;
    for (int k = 0; k < mesh.nk(b); ++k)
      for (int j = 0; j < mesh.nj(b); ++j)
        for (int i = 0; i < mesh.ni(b); ++i, ++q) {
          const int s = iblank[q] == connectivity::kHole ? 0 : iblank[q] == connectivity::kField ? 1 : 2;
          const std::size_t node = mesh.node(b, i, j, k);
          strength[node] = std::max(strength[node], s);
        }
  }
  OversetNodes o;
  o.role.resize(n);
  for (std::size_t k = 0; k < n; ++k) o.role[k] = strength[k] == 2 ? NodeRole::Receptor : strength[k] == 1 ? NodeRole::Field : NodeRole::Hole;
  // Donors: the trilinear weights of the donor cell's corners (corner c at (i + c&1, j + (c>>1)&1,
  // k + c>>2); a planar cell uses corners 0..3). A seam node is one receptor: its first record counts.
  std::map<std::size_t, Donors> donors_of;
  for (const connectivity::Receptor& r : dci.receptors) {
    const int b = block[static_cast<std::size_t>(r.grid)], bd = block[static_cast<std::size_t>(r.donor_grid)];
    const std::size_t node = mesh.node(b, r.ijk.i, r.ijk.j, r.ijk.k);
    if (donors_of.count(node)) continue;
    Donors d = order == DonorOrder::Quadratic ? quadratic_donors(mesh, bd, r, strength) : Donors{};
    if (d.empty())
      for (int c = 0; c < (planar ? 4 : 8); ++c)
        if (const double w = r.weights[static_cast<std::size_t>(c)]; w != 0)
          add_donor(d, mesh.node(bd, r.donor.i + (c & 1), r.donor.j + ((c >> 1) & 1), r.donor.k + (c >> 2)), w);
    donors_of[node] = std::move(d);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (o.role[k] != NodeRole::Receptor) continue;
    auto it = donors_of.find(k);
    if (it == donors_of.end()) {  // an accepted orphan
      o.role[k] = NodeRole::Hole;
      ++o.orphans;
      continue;
    }
    for (const auto& [m, w] : it->second)
      if (strength[m] == 0)
        throw InputError(source + ": the donor cell of " + mesh.describe(k) + " has a hole corner, " + mesh.describe(m) + " (a damaged connectivity file?)");
    o.receptors.push_back(k);
    o.donors.insert(o.donors.end(), it->second.begin(), it->second.end());
    o.donor_start.push_back(o.donors.size());
  }
  return o;
}

template OversetNodes overset_nodes<2>(const DualMesh<2>&, const connectivity::DomainConnectivity&, const std::string&, bool, DonorOrder);
template OversetNodes overset_nodes<3>(const DualMesh<3>&, const connectivity::DomainConnectivity&, const std::string&, bool, DonorOrder);

}  // namespace towtank
