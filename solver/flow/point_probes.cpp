#include "solver/flow/point_probes.hpp"

#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "shared/error.hpp"
#include "suggar_like/grid_locator.hpp"

namespace towtank {

template <int D>
PointProbes<D>::PointProbes(const std::vector<StructuredBlock>& blocks, const DualMesh<D>& mesh, std::vector<ProbePoint> probes, const std::string& where,
                            const std::vector<NodeRole>* roles, bool moving)
    : points_(std::move(probes)), mesh_(mesh), where_(where) {
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    bool seam = true;  // j = 0 and j = nj-1 are one surface: the cell walk wraps
    for (int k = 0; k < blocks[b].nk(); ++k)
      for (int i = 0; i < blocks[b].ni(); ++i)
        seam = seam && mesh.node(static_cast<int>(b), i, 0, k) == mesh.node(static_cast<int>(b), i, blocks[b].nj() - 1, k);
    locators_.push_back(std::make_unique<connectivity::GridLocator>(blocks[b], seam));
    planar_z_.push_back(blocks[b].z()[0]);
  }
  relocate(roles, moving);
}

template <int D>
PointProbes<D>::~PointProbes() = default;

// Each probe in the first block whose cell there has no hole corner: the point taken into the
// block's reference position (the inverse of its placement), where its locator was built.
template <int D>
void PointProbes<D>::relocate(const std::vector<NodeRole>* roles, bool moving) {
  probes_.clear();
  for (std::size_t n = 0; n < points_.size(); ++n) {
    ProbePoint pr = points_[n];
    std::optional<connectivity::CellHit> hit;
    std::size_t block = 0;
    auto usable = [&](const connectivity::CellHit& h, std::size_t b) {
      if (!roles) return true;
      for (int c = 0; c < kCorners; ++c) {
        const IJK p = connectivity::cell_corner(h.cell, c);
        if ((*roles)[mesh_.node(static_cast<int>(b), p.i, p.j, p.k)] == NodeRole::Hole) return false;
      }
      return true;
    };
    for (; block < locators_.size() && !hit; ++block) {
      if (D == 2) pr.point.z() = planar_z_[block];
      Eigen::Vector3d there = mesh_.placement(static_cast<int>(block)).inverse().apply(pr.point);
      if (D == 2) there.z() = planar_z_[block];
      hit = locators_[block]->locate(there);
      if (hit && !usable(*hit, block)) hit.reset();
    }
    if (!hit && moving) {  // covered by a body now: no value
      Located l{pr, {}, {}};
      l.weights.fill(std::numeric_limits<double>::quiet_NaN());
      l.nodes.fill(0);
      probes_.push_back(l);
      continue;
    }
    if (!hit) {
      char at[96];
      if (D == 2) std::snprintf(at, sizeof at, "(%g, %g)", pr.point.x(), pr.point.y());
      else std::snprintf(at, sizeof at, "(%g, %g, %g)", pr.point.x(), pr.point.y(), pr.point.z());
      throw InputError(where_ + ": probes[" + std::to_string(n) + "] '" + pr.name + "' at " + at + " lies outside the grid" +
                       (roles ? " (or only in holes of the overset grids)" : "") + "; move it inside");
    }
    --block;
    const connectivity::CellWeights w = connectivity::trilinear_weights(hit->xi, D == 2);
    Located l{pr, {}, {}};
    for (int c = 0; c < kCorners; ++c) {
      const IJK p = connectivity::cell_corner(hit->cell, c);
      l.nodes[static_cast<std::size_t>(c)] = mesh_.node(static_cast<int>(block), p.i, p.j, p.k);
      l.weights[static_cast<std::size_t>(c)] = w[static_cast<std::size_t>(c)];
    }
    probes_.push_back(l);
  }
}

template <int D>
double PointProbes<D>::value(std::size_t k, const std::vector<double>& field) const {
  double sum = 0;
  for (int c = 0; c < kCorners; ++c) sum += probes_[k].weights[static_cast<std::size_t>(c)] * field[probes_[k].nodes[static_cast<std::size_t>(c)]];
  return sum;
}

template <int D>
void PointProbes<D>::write_header(std::ostream& out) const {
  static const char* names[] = {"_u", "_v", "_w"};
  out << "step,time";
  for (const Located& l : probes_) {
    for (int c = 0; c < D; ++c) out << "," << l.probe.name << names[c];
    out << "," << l.probe.name << "_p";
  }
  out << "\n";
}

template <int D>
void PointProbes<D>::write_row(std::ostream& out, long step, double time, const std::vector<const std::vector<double>*>& fields) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%ld,%.17g", step, time);
  out << buf;
  for (std::size_t k = 0; k < probes_.size(); ++k)
    for (const std::vector<double>* f : fields) {
      std::snprintf(buf, sizeof buf, ",%.10e", value(k, *f));
      out << buf;
    }
  out << "\n";
}

template class PointProbes<2>;
template class PointProbes<3>;

}  // namespace towtank
