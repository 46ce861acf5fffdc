#include "suggar_like/wall_weights.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <nanoflann.hpp>

#include "shared/error.hpp"

namespace towtank::connectivity {
namespace {

// Samples closer to an element's plane than this share of its longest edge lie on it.
constexpr double kSameSurface = 0.25;
// The normals of a sample and an element that covers it are less than 60 degrees apart.
constexpr double kSameSide = 0.5;
constexpr double kInside = 1e-6;  // barycentric slack: no cracks along an element's edges

// The in-plane directions of a face, in increasing order, and where its points sit.
struct FaceAxes {
  int d, d1, d2;
  int fixed, inner;  // the face's index along d, and the layer next to it inside the block
};

FaceAxes axes_of(const StructuredBlock& b, int face) {
  const int d = face / 2, side = face % 2;
  const std::array<int, 3> n{b.ni(), b.nj(), b.nk()};
  const int d1 = d == 0 ? 1 : 0, d2 = d == 2 ? 1 : 2;
  const int fixed = side ? n[static_cast<std::size_t>(d)] - 1 : 0;
  return {d, d1, d2, fixed, side ? fixed - 1 : 1};
}

// One wall face: its points (a + na b), and its panels' triangles (segments when planar).
struct Element {
  Eigen::Vector3d p0, p1, p2, normal;  // normal: unit, from the fluid into the wall
  double longest = 0;
};

struct WallFace {
  std::size_t grid = 0;
  int face = 0;
  std::string name;
  bool planar = false;
  int na = 0, nb = 0;
  std::vector<Eigen::Vector3d> x;     // the face's points
  std::vector<double> sign;           // per panel: +1 when d/da x d/db points into the wall
  std::vector<bool> hole;             // per panel: a corner is a hole (it neither counts nor covers)
  std::vector<Element> elements;      // two per panel (one when planar)
  std::vector<Eigen::Vector3d> centre;
  double reach = 0;                   // the largest distance of an element's point from its centre
  Eigen::Vector3d lo, hi;

  const Eigen::Vector3d& at(int a, int b) const { return x[static_cast<std::size_t>(a + na * b)]; }
  int panels_a() const { return na - 1; }
  int panels_b() const { return planar ? 1 : nb - 1; }
};

WallFace make_face(const AssemblyGrid& g, std::size_t grid, int face, const std::vector<bool>* holes) {
  const StructuredBlock& b = g.block;
  const FaceAxes ax = axes_of(b, face);
  const std::array<int, 3> n{b.ni(), b.nj(), b.nk()};
  WallFace w;
  w.grid = grid, w.face = face, w.planar = b.is_planar();
  w.name = b.name() + "." + face_name(face);
  w.na = n[static_cast<std::size_t>(ax.d1)], w.nb = n[static_cast<std::size_t>(ax.d2)];
  auto index = [&](int layer, int a, int c) {
    std::array<int, 3> ijk{};
    ijk[static_cast<std::size_t>(ax.d)] = layer, ijk[static_cast<std::size_t>(ax.d1)] = a, ijk[static_cast<std::size_t>(ax.d2)] = c;
    return b.index(ijk[0], ijk[1], ijk[2]);
  };
  auto point = [&](int layer, int a, int c) { return b.point(index(layer, a, c)); };
  for (int c = 0; c < w.nb; ++c)
    for (int a = 0; a < w.na; ++a) w.x.push_back(point(ax.fixed, a, c));
  const auto box = [&] {
    Eigen::Vector3d lo = w.x.front(), hi = w.x.front();
    for (const auto& p : w.x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return std::array<Eigen::Vector3d, 2>{lo, hi};
  }();
  w.lo = box[0], w.hi = box[1];
  const bool thin = n[static_cast<std::size_t>(ax.d)] < 2;
  if (thin) throw InputError("grid '" + b.name() + "': wall face " + face_name(face) + " of a block one point thick");
  for (int c = 0; c < w.panels_b(); ++c)
    for (int a = 0; a < w.panels_a(); ++a) {
      const int cn = w.planar ? 1 : 2;
      bool hole = false;
      for (int da = 0; da < 2; ++da)
        for (int dc = 0; dc < cn; ++dc) hole = hole || (holes && (*holes)[index(ax.fixed, a + da, c + dc)]);
      w.hole.push_back(hole);
      // Into the wall is away from the layer inside the block.
      Eigen::Vector3d out = Eigen::Vector3d::Zero();
      for (int da = 0; da < 2; ++da)
        for (int dc = 0; dc < cn; ++dc) out += point(ax.fixed, a + da, c + dc) - point(ax.inner, a + da, c + dc);
      auto add = [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
        Element e{p0, p1, p2, Eigen::Vector3d::Zero(), 0};
        if (w.planar) {
          const Eigen::Vector3d t = p1 - p0;
          e.normal = Eigen::Vector3d(t.y(), -t.x(), 0);
          e.longest = t.norm();
        } else {
          e.normal = (p1 - p0).cross(p2 - p0);
          e.longest = std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
        }
        if (hole || !(e.normal.norm() > 1e-14 * e.longest * e.longest)) return;  // a hole's panel, or a degenerate one (a pole)
        e.normal.normalize();
        if (e.normal.dot(out) < 0) e.normal = -e.normal;
        const Eigen::Vector3d m = w.planar ? Eigen::Vector3d((p0 + p1) / 2) : Eigen::Vector3d((p0 + p1 + p2) / 3);
        w.reach = std::max({w.reach, (p0 - m).norm(), (p1 - m).norm(), w.planar ? 0.0 : (p2 - m).norm()});
        w.elements.push_back(e);
        w.centre.push_back(m);
      };
      if (w.planar) {
        const Eigen::Vector3d t = w.at(a + 1, 0) - w.at(a, 0);
        add(w.at(a, 0), w.at(a + 1, 0), w.at(a + 1, 0));
        w.sign.push_back(Eigen::Vector3d(t.y(), -t.x(), 0).dot(out) >= 0 ? 1.0 : -1.0);
      } else {
        const Eigen::Vector3d &x00 = w.at(a, c), &x10 = w.at(a + 1, c), &x11 = w.at(a + 1, c + 1), &x01 = w.at(a, c + 1);
        add(x00, x10, x11);
        add(x00, x11, x01);
        w.sign.push_back((x11 - x00).cross(x01 - x10).dot(out) >= 0 ? 1.0 : -1.0);
      }
    }
  return w;
}

// A k-d tree over the element centres of one face.
struct CentreTree {
  struct Points {
    const std::vector<Eigen::Vector3d>& c;
    std::size_t kdtree_get_point_count() const { return c.size(); }
    double kdtree_get_pt(std::size_t n, std::size_t axis) const { return c[n][static_cast<Eigen::Index>(axis)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 3, std::uint32_t>;
  Points points;
  Index index;
  explicit CentreTree(const std::vector<Eigen::Vector3d>& c) : points{c}, index(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index.buildIndex();
  }
};

bool covers(const Element& e, bool planar, const Eigen::Vector3d& x, const Eigen::Vector3d& normal) {
  if (e.normal.dot(normal) < kSameSide) return false;
  const Eigen::Vector3d r = x - e.p0;
  const double off = r.dot(e.normal);
  if (std::abs(off) > kSameSurface * e.longest) return false;
  if (planar) {
    const Eigen::Vector3d t = e.p1 - e.p0;
    const double s = r.dot(t) / t.squaredNorm();
    return s >= -kInside && s <= 1 + kInside;
  }
  // Barycentric coordinates of the projection in the element's plane.
  const Eigen::Vector3d y = r - off * e.normal, u = e.p1 - e.p0, v = e.p2 - e.p0;
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), yu = y.dot(u), yv = y.dot(v);
  const double det = uu * vv - uv * uv;
  const double l1 = (vv * yu - uv * yv) / det, l2 = (uu * yv - uv * yu) / det;
  return l1 >= -kInside && l2 >= -kInside && l1 + l2 <= 1 + kInside;
}

struct Earlier {
  const WallFace* face;
  const CentreTree* tree;
};

// Area and uncovered area of one quarter of a panel (the corner (ca, cb) of panel (a, c)).
std::array<double, 2> quarter_area(const WallFace& w, int a, int c, int ca, int cb, const std::vector<Earlier>& earlier, int m) {
  std::vector<const Element*> near;
  std::vector<std::pair<std::uint32_t, double>> found;
  auto sample = [&](double u, double v, Eigen::Vector3d& x, Eigen::Vector3d& normal) {
    if (w.planar) {
      const Eigen::Vector3d &x0 = w.at(a, 0), &x1 = w.at(a + 1, 0);
      const Eigen::Vector3d t = x1 - x0;
      x = x0 + u * t;
      normal = Eigen::Vector3d(t.y(), -t.x(), 0);
      const double da = normal.norm();
      if (da > 0) normal *= w.sign[static_cast<std::size_t>(a)] / da;
      return da;
    }
    const Eigen::Vector3d &x00 = w.at(a, c), &x10 = w.at(a + 1, c), &x11 = w.at(a + 1, c + 1), &x01 = w.at(a, c + 1);
    x = (1 - u) * (1 - v) * x00 + u * (1 - v) * x10 + u * v * x11 + (1 - u) * v * x01;
    const Eigen::Vector3d xu = (1 - v) * (x10 - x00) + v * (x11 - x01), xv = (1 - u) * (x01 - x00) + u * (x11 - x10);
    normal = xu.cross(xv);
    const double da = normal.norm();
    if (da > 0) normal *= w.sign[static_cast<std::size_t>(a + w.panels_a() * c)] / da;
    return da;
  };
  // Candidates: elements of earlier faces whose centres are near the quarter's centre.
  Eigen::Vector3d centre, ignore;
  sample(0.25 + 0.5 * ca, w.planar ? 0.0 : 0.25 + 0.5 * cb, centre, ignore);
  double radius = 0;
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < (w.planar ? 1 : 2); ++q) {
      Eigen::Vector3d corner;
      sample(0.5 * (ca + p), w.planar ? 0.0 : 0.5 * (cb + q), corner, ignore);
      radius = std::max(radius, (corner - centre).norm());
    }
  for (const Earlier& e : earlier) {
    const double r = radius + e.face->reach * (1 + kSameSurface) + 1e-12;
    found.clear();
    e.tree->index.radiusSearch(centre.data(), r * r, found, nanoflann::SearchParams(32, 0, false));
    for (const auto& [k, d2] : found) near.push_back(&e.face->elements[k]);
  }
  const int mb = w.planar ? 1 : m;
  double area = 0, uncovered = 0;
  for (int s = 0; s < m; ++s)
    for (int t = 0; t < mb; ++t) {
      Eigen::Vector3d x, normal;
      const double u = 0.5 * ca + 0.5 * (s + 0.5) / m, v = w.planar ? 0.0 : 0.5 * cb + 0.5 * (t + 0.5) / m;
      const double da = sample(u, v, x, normal);
      area += da;
      if (std::none_of(near.begin(), near.end(), [&](const Element* el) { return covers(*el, w.planar, x, normal); })) uncovered += da;
    }
  return {area, uncovered};
}

bool boxes_overlap(const WallFace& p, const WallFace& q) {
  const double pad = (1 + kSameSurface) * std::max(p.reach, q.reach);
  return ((p.lo.array() - pad) <= q.hi.array()).all() && ((q.lo.array() - pad) <= p.hi.array()).all();
}

// The weights of face w's points, from the earlier faces of its object.
std::vector<double> face_weights(const WallFace& w, const std::vector<Earlier>& earlier, int m) {
  std::vector<double> area(w.x.size(), 0.0), uncovered(w.x.size(), 0.0);
  const std::int64_t panels = std::int64_t(w.panels_a()) * w.panels_b();
  std::vector<std::array<double, 8>> quarters(static_cast<std::size_t>(panels));
  const bool any_hole = std::find(w.hole.begin(), w.hole.end(), true) != w.hole.end();
  if (earlier.empty() && !any_hole) return std::vector<double>(w.x.size(), 1.0);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t p = 0; p < panels; ++p) {
    const int a = int(p % w.panels_a()), c = int(p / w.panels_a());
    for (int ca = 0; ca < 2; ++ca)
      for (int cb = 0; cb < (w.planar ? 1 : 2); ++cb) {
        auto q = quarter_area(w, a, c, ca, cb, earlier, m);
        if (w.hole[static_cast<std::size_t>(p)]) q[1] = 0;  // a hole's panel counts nothing
        quarters[static_cast<std::size_t>(p)][static_cast<std::size_t>(4 * ca + 2 * cb)] = q[0];
        quarters[static_cast<std::size_t>(p)][static_cast<std::size_t>(4 * ca + 2 * cb + 1)] = q[1];
      }
  }
  for (std::int64_t p = 0; p < panels; ++p) {
    const int a = int(p % w.panels_a()), c = int(p / w.panels_a());
    for (int ca = 0; ca < 2; ++ca)
      for (int cb = 0; cb < (w.planar ? 1 : 2); ++cb) {
        const std::size_t n = static_cast<std::size_t>(a + ca + w.na * (c + cb));
        area[n] += quarters[static_cast<std::size_t>(p)][static_cast<std::size_t>(4 * ca + 2 * cb)];
        uncovered[n] += quarters[static_cast<std::size_t>(p)][static_cast<std::size_t>(4 * ca + 2 * cb + 1)];
      }
  }
  std::vector<double> weight(w.x.size(), 1.0);
  for (std::size_t n = 0; n < w.x.size(); ++n)
    if (area[n] > 0) weight[n] = std::clamp(uncovered[n] / area[n], 0.0, 1.0);
  return weight;
}

}  // namespace

double WallWeights::at(std::size_t grid, int face, int i, int j, int k) const {
  const std::vector<double>& w = weight[grid][static_cast<std::size_t>(face)];
  if (w.empty()) return 1.0;
  const std::array<int, 3> ijk{i, j, k};
  const int d = face / 2, d1 = d == 0 ? 1 : 0, d2 = d == 2 ? 1 : 2;
  return w.at(static_cast<std::size_t>(ijk[static_cast<std::size_t>(d1)]) +
              stride[grid][static_cast<std::size_t>(face)] * static_cast<std::size_t>(ijk[static_cast<std::size_t>(d2)]));
}

WallWeights wall_weights(const Assembly& assembly, int samples, const std::vector<std::vector<bool>>* holes) {
  if (samples < 1) throw InputError("wall weights: at least one sample per quarter");
  WallWeights out;
  out.weight.resize(assembly.grids.size());
  out.stride.resize(assembly.grids.size());
  // Each object's wall faces, in rank order.
  std::map<std::string, std::vector<WallFace>> walls;
  for (std::size_t g = 0; g < assembly.grids.size(); ++g) {
    const AssemblyGrid& grid = assembly.grids[g];
    for (int f = 0; f < (grid.block.is_planar() ? 4 : 6); ++f)
      if (grid.faces[static_cast<std::size_t>(f)] == FaceKind::Wall) walls[grid.object].push_back(make_face(grid, g, f, holes ? &(*holes)[g] : nullptr));
  }
  for (const auto& [object, faces] : walls) {
    std::vector<std::unique_ptr<CentreTree>> trees;
    for (const WallFace& w : faces) trees.push_back(std::make_unique<CentreTree>(w.centre));
    for (std::size_t p = 0; p < faces.size(); ++p) {
      std::vector<Earlier> earlier;
      for (std::size_t q = 0; q < p; ++q)
        if (faces[q].grid != faces[p].grid && !faces[q].elements.empty() && boxes_overlap(faces[p], faces[q]))
          earlier.push_back({&faces[q], trees[q].get()});
      std::vector<double> w = face_weights(faces[p], earlier, samples);
      if (std::any_of(w.begin(), w.end(), [](double v) { return v < 1 - 1e-12; })) out.overlapped.push_back(faces[p].name);
      out.stride[faces[p].grid][static_cast<std::size_t>(faces[p].face)] = static_cast<std::size_t>(faces[p].na);
      out.weight[faces[p].grid][static_cast<std::size_t>(faces[p].face)] = std::move(w);
    }
  }
  return out;
}

}  // namespace towtank::connectivity
