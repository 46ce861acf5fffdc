#include "suggar_like/body_surface.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "shared/error.hpp"

namespace towtank::connectivity {
namespace {

struct Plane {
  Eigen::Vector3d point, normal;
  Eigen::Vector3d mirror(const Eigen::Vector3d& x) const { return x - 2 * normal.dot(x - point) * normal; }
};

// The points of one face of a block, as a 2D array (u fastest).
struct FacePoints {
  int nu = 0, nv = 0;
  std::vector<Eigen::Vector3d> p;
  const Eigen::Vector3d& at(int u, int v) const { return p[static_cast<std::size_t>(u + nu * v)]; }
};

FacePoints face_points(const StructuredBlock& b, int face) {
  FacePoints f;
  const int axis = face / 2, fixed = face % 2 == 0 ? 0 : b.dims()[axis] - 1;
  const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
  f.nu = b.dims()[ua];
  f.nv = b.is_planar() ? 1 : b.dims()[va];
  for (int v = 0; v < f.nv; ++v)
    for (int u = 0; u < f.nu; ++u) {
      std::array<int, 3> idx{};
      idx[axis] = fixed;
      idx[ua] = u;
      idx[va] = b.is_planar() ? 0 : v;
      f.p.push_back(b.point(idx[0], idx[1], idx[2]));
    }
  return f;
}

Plane fit_plane(const FacePoints& f, bool planar, const std::string& where) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : f.p) c += x;
  c /= static_cast<double>(f.p.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : f.p) cov += (x - c) * (x - c).transpose();
  Plane pl{c, Eigen::Vector3d::UnitZ()};
  if (planar) {
    // A line in the xy plane: its normal is the in-plane direction of least spread.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov.topLeftCorner<2, 2>());
    pl.normal = Eigen::Vector3d(es.eigenvectors()(0, 0), es.eigenvectors()(1, 0), 0).normalized();
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    pl.normal = es.eigenvectors().col(0).normalized();
  }
  double size = 0, off = 0;
  for (const auto& x : f.p) {
    size = std::max(size, (x - c).norm());
    off = std::max(off, std::abs(pl.normal.dot(x - c)));
  }
  if (off > 1e-6 * std::max(size, 1e-300))
    throw InputError(where + ": the symmetry face is not planar (points up to " + std::to_string(off) +
                     " off its best-fit plane); declare it as what it is");
  return pl;
}

// Merges coincident vertices (within `tol`) by hashing them on a grid of cells of size tol.
class VertexMerger {
 public:
  explicit VertexMerger(double tol) : tol_(tol) {}
  std::uint32_t add(const Eigen::Vector3d& x) {
    const auto key = [&](int dx, int dy, int dz) {
      const auto q = [&](double v, int d) { return static_cast<long long>(std::floor(v / tol_)) + d; };
      return Key{q(x[0], dx), q(x[1], dy), q(x[2], dz)};
    };
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(dx, dy, dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t v : it->second)
            if ((vertices_[v] - x).cwiseAbs().maxCoeff() <= tol_) return v;
        }
    const auto id = static_cast<std::uint32_t>(vertices_.size());
    vertices_.push_back(x);
    cells_[key(0, 0, 0)].push_back(id);
    return id;
  }
  std::vector<Eigen::Vector3d> take() { return std::move(vertices_); }

 private:
  struct Key {
    long long a, b, c;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<long long>()(k.a * 73856093LL ^ k.b * 19349663LL ^ k.c * 83492791LL);
    }
  };
  double tol_;
  std::vector<Eigen::Vector3d> vertices_;
  std::unordered_map<Key, std::vector<std::uint32_t>, Hash> cells_;
};

// The facets of one face, as vertex positions: triangles (3D) or segments (planar).
void add_face_facets(const FacePoints& f, bool planar, std::vector<std::vector<Eigen::Vector3d>>& out) {
  if (planar) {
    for (int u = 0; u + 1 < f.nu; ++u) out.push_back({f.at(u, 0), f.at(u + 1, 0)});
    return;
  }
  for (int v = 0; v + 1 < f.nv; ++v)
    for (int u = 0; u + 1 < f.nu; ++u) {
      out.push_back({f.at(u, v), f.at(u + 1, v), f.at(u + 1, v + 1)});
      out.push_back({f.at(u, v), f.at(u + 1, v + 1), f.at(u, v + 1)});
    }
}

std::string point_text(const Eigen::Vector3d& x) {
  std::ostringstream s;
  s << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}

// Orientation of p relative to the edge a -> b in the (y, z) plane.
double orient_yz(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  return (b[1] - a[1]) * (p[2] - a[2]) - (b[2] - a[2]) * (p[1] - a[1]);
}

}  // namespace

BodySurface BodySurface::from_walls(const std::string& object, const std::vector<const AssemblyGrid*>& grids,
                                    const std::string& source) {
  const std::string where = source + ": object '" + object + "'";
  BodySurface s;
  s.planar_ = !grids.empty() && grids.front()->block.is_planar();
  std::vector<std::vector<Eigen::Vector3d>> raw;
  std::vector<Plane> planes;
  double size = 0;
  for (const AssemblyGrid* g : grids) {
    const auto box = g->block.bounding_box();
    size = std::max(size, (box[1] - box[0]).norm());
    for (int face = 0; face < (s.planar_ ? 4 : 6); ++face) {
      if (g->faces[face] == FaceKind::Wall) add_face_facets(face_points(g->block, face), s.planar_, raw);
      if (g->faces[face] == FaceKind::Symmetry)
        planes.push_back(fit_plane(face_points(g->block, face), s.planar_,
                                   where + ", grid '" + g->block.name() + "' face " + face_name(face)));
    }
  }
  if (raw.empty()) throw InputError(where + ": no wall faces");
  if (!planes.empty()) {
    for (const Plane& p : planes)
      if (p.normal.cross(planes.front().normal).norm() > 1e-6 ||
          std::abs(planes.front().normal.dot(p.point - planes.front().point)) > 1e-6 * size)
        throw InputError(where + ": its symmetry faces lie in different planes; one symmetry plane per body");
    const std::size_t n = raw.size();
    for (std::size_t f = 0; f < n; ++f) {
      std::vector<Eigen::Vector3d> m;
      for (const auto& x : raw[f]) m.push_back(planes.front().mirror(x));
      std::reverse(m.begin(), m.end());
      raw.push_back(m);
    }
  }
  VertexMerger merger(1e-9 * std::max(size, 1e-300));
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;
  for (const auto& facet : raw) {
    std::array<std::uint32_t, 3> ids{};
    for (std::size_t v = 0; v < facet.size(); ++v) ids[v] = merger.add(facet[v]);
    const std::size_t n = facet.size();
    bool degenerate = false;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) degenerate = degenerate || ids[a] == ids[b];
    if (degenerate) continue;
    for (std::size_t v = 0; v < n; ++v) s.facets_.push_back(ids[v]);
    if (s.planar_) {
      ++edge_use[{ids[0], ids[0]}];
      ++edge_use[{ids[1], ids[1]}];
    } else {
      for (std::size_t v = 0; v < 3; ++v) {
        const std::uint32_t a = ids[v], b = ids[(v + 1) % 3];
        ++edge_use[{std::min(a, b), std::max(a, b)}];
      }
    }
  }
  s.vertices_ = merger.take();
  std::size_t open = 0;
  Eigen::Vector3d first_open = Eigen::Vector3d::Zero();
  for (const auto& [edge, uses] : edge_use)
    if (uses % 2 != 0) {
      if (open++ == 0) first_open = 0.5 * (s.vertices_[edge.first] + s.vertices_[edge.second]);
    }
  if (open > 0)
    throw InputError(where + ": its wall surface does not close: " + std::to_string(open) + (s.planar_ ? " open ends" : " open edges") +
                     ", the first at " + point_text(first_open) +
                     "; declare the missing wall faces, or the symmetry plane that closes a half body" +
                     (grids.size() > 1 ? std::string(" (walls of overlapping grids do not close: such a body cannot cut holes yet, docs/flow-solver.md, Overlapping walls)") : std::string()));
  s.lo_ = s.hi_ = s.vertices_.front();
  for (const auto& v : s.vertices_) {
    s.lo_ = s.lo_.cwiseMin(v);
    s.hi_ = s.hi_.cwiseMax(v);
  }
  s.build_bins();
  return s;
}

int BodySurface::bin_of(double v, int axis) const {
  const int a = axis + 1;  // bins are over y (and z)
  const double span = hi_[a] - lo_[a];
  if (!(span > 0)) return 0;
  const int b = static_cast<int>(std::floor((v - lo_[a]) / span * bins_[axis]));
  return std::clamp(b, 0, bins_[axis] - 1);
}

void BodySurface::build_bins() {
  const std::size_t nf = facet_count(), per = planar_ ? 2 : 3;
  const int n = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(nf) / 2.0)), 1, 1024);
  bins_ = planar_ ? std::array<int, 2>{std::clamp(static_cast<int>(nf / 2), 1, 1 << 16), 1} : std::array<int, 2>{n, n};
  const std::size_t nbins = static_cast<std::size_t>(bins_[0]) * bins_[1];
  std::vector<std::vector<std::uint32_t>> lists(nbins);
  for (std::size_t f = 0; f < nf; ++f) {
    Eigen::Vector3d lo = vertices_[facets_[f * per]], hi = lo;
    for (std::size_t v = 1; v < per; ++v) {
      lo = lo.cwiseMin(vertices_[facets_[f * per + v]]);
      hi = hi.cwiseMax(vertices_[facets_[f * per + v]]);
    }
    const int y0 = bin_of(lo[1], 0), y1 = bin_of(hi[1], 0);
    const int z0 = planar_ ? 0 : bin_of(lo[2], 1), z1 = planar_ ? 0 : bin_of(hi[2], 1);
    for (int bz = z0; bz <= z1; ++bz)
      for (int by = y0; by <= y1; ++by) lists[static_cast<std::size_t>(by + bins_[0] * bz)].push_back(static_cast<std::uint32_t>(f));
  }
  bin_start_.assign(nbins + 1, 0);
  for (std::size_t b = 0; b < nbins; ++b) bin_start_[b + 1] = bin_start_[b] + static_cast<std::uint32_t>(lists[b].size());
  bin_facets_.reserve(bin_start_.back());
  for (const auto& l : lists) bin_facets_.insert(bin_facets_.end(), l.begin(), l.end());
}

bool BodySurface::contains(const Eigen::Vector3d& p) const {
  const int n = planar_ ? 2 : 3;
  for (int a = 0; a < n; ++a)
    if (p[a] < lo_[a] || p[a] > hi_[a]) return false;
  return planar_ ? contains_2d(p) : contains_3d(p);
}

bool BodySurface::contains_2d(const Eigen::Vector3d& p) const {
  const std::size_t b = static_cast<std::size_t>(bin_of(p[1], 0));
  bool inside = false;
  for (std::uint32_t q = bin_start_[b]; q < bin_start_[b + 1]; ++q) {
    const std::uint32_t f = bin_facets_[q];
    const Eigen::Vector3d& a = vertices_[facets_[2 * f]];
    const Eigen::Vector3d& c = vertices_[facets_[2 * f + 1]];
    // Half-open in y: a vertex exactly at p.y belongs to the segment above it only.
    if ((a[1] > p[1]) == (c[1] > p[1])) continue;
    const double x = a[0] + (p[1] - a[1]) * (c[0] - a[0]) / (c[1] - a[1]);
    if (x > p[0]) inside = !inside;
  }
  return inside;
}

bool BodySurface::contains_3d(const Eigen::Vector3d& p) const {
  const std::size_t b = static_cast<std::size_t>(bin_of(p[1], 0) + bins_[0] * bin_of(p[2], 1));
  bool inside = false;
  for (std::uint32_t q = bin_start_[b]; q < bin_start_[b + 1]; ++q) {
    const std::uint32_t f = bin_facets_[q];
    const std::uint32_t id[3] = {facets_[3 * f], facets_[3 * f + 1], facets_[3 * f + 2]};
    double e[3];
    int sign[3];
    for (int v = 0; v < 3; ++v) {
      const std::uint32_t u = id[v], w = id[(v + 1) % 3];
      const bool canonical = u < w;
      // Evaluated in canonical vertex order, so the facets on both sides of an edge compute the
      // same number; zero is perturbed towards + in that order.
      const double o = canonical ? orient_yz(vertices_[u], vertices_[w], p) : orient_yz(vertices_[w], vertices_[u], p);
      const int s = o >= 0 ? 1 : -1;
      sign[v] = canonical ? s : -s;
      e[v] = canonical ? o : -o;
    }
    if (sign[0] != sign[1] || sign[1] != sign[2]) continue;
    const double sum = e[0] + e[1] + e[2];
    if (sum == 0) continue;
    // e[v] is twice the area opposite vertex v + 2 (the edge v -> v+1 faces it).
    const double x = (e[1] * vertices_[id[0]][0] + e[2] * vertices_[id[1]][0] + e[0] * vertices_[id[2]][0]) / sum;
    if (x > p[0]) inside = !inside;
  }
  return inside;
}

}  // namespace towtank::connectivity
