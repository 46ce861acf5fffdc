#include "suggar_like/connectivity_engine.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <numeric>

#include "shared/error.hpp"

namespace towtank::connectivity {
namespace {

enum Flag : std::uint8_t {
  kCut = 1,          // inside a body
  kUncovered = 2,    // a point of a grid with overset faces that no other grid covers
  kMandatory = 4,    // within fringe_layers of an overset face
  kFiner = 8,        // a finer grid covers it
  kFinerOff = 16,    // ... but no valid donor cell: stays a field point
  kGrown = 32,       // a hole grown by one layer because a fringe point had no donor
  kHoleFringe = 64,  // a field point whose stencil reached a hole (this pass)
  kNearHole = 128,   // within four index layers of a cut hole: searched in every grid
};

constexpr int kNearHoleLayers = 4;
// How far (parametric units, across the donor grid's boundary) a point on its grid's boundary
// (a wall, the far field) may lie outside its donor cell: a quarter of the donor's first cell (the
// chords of a concave boundary of radius R with cells of angle a miss it by R a^2 / 8).
constexpr double kBoundarySlack = 0.25;

// The faces of a grid that bound the domain: not overset, no O-grid seam (a planar grid's k faces
// are no boundary).
std::array<bool, 6> physical_faces(const AssemblyGrid& g) {
  std::array<bool, 6> f{};
  for (std::size_t k = 0; k < (g.block.is_planar() ? 4u : 6u); ++k) f[k] = g.faces[k] != FaceKind::Overset && g.faces[k] != FaceKind::Seam;
  if (g.periodic_j()) f[JMin] = f[JMax] = false;
  return f;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct ConnectivityEngine::GridState {
  std::vector<std::int8_t> status;
  std::vector<std::uint8_t> flags;
  std::vector<std::uint32_t> start, previous_start;  // CSR over points
  std::vector<Candidate> candidates, previous;
  std::vector<std::int32_t> chosen;  // per point: index into candidates, -1 none
  std::vector<int> search_order;     // other grids, finest first
  std::vector<float> measure;        // each point's own cell measure (it never changes: motions are rigid)
  std::vector<std::uint8_t> near_hole;  // set_statuses' scratch: 1 where a hole's stencil reaches
};

std::size_t AssemblyStats::receptors() const {
  std::size_t n = 0;
  for (const auto& g : grids) n += g.receptors;
  return n;
}
std::size_t AssemblyStats::orphans() const {
  std::size_t n = 0;
  for (const auto& g : grids) n += g.orphans;
  return n;
}

ConnectivityEngine::ConnectivityEngine(const Assembly& assembly) : assembly_(assembly) {
  validate_assembly(assembly_);
  const std::size_t n = assembly_.grids.size();
  if (n > 32000) throw InputError(assembly_.source + ": more than 32000 grids");
  for (const AssemblyGrid& g : assembly_.grids) {
    if (g.block.cell_count() >= (std::size_t(1) << 32))
      throw InputError(assembly_.source + ": grid '" + g.block.name() + "' has more than 2^32 cells; split it");
    locators_.push_back(std::make_unique<GridLocator>(g.block, g.periodic_j()));
    locators_.back()->set_physical_faces(physical_faces(g));
  }
  const std::int64_t grids = std::int64_t(n);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t g = 0; g < grids; ++g) locators_[std::size_t(g)]->build_tree();
  std::map<std::string, std::vector<std::size_t>> walls;
  for (std::size_t g = 0; g < n; ++g)
    if (assembly_.grids[g].has_face(FaceKind::Wall)) walls[assembly_.grids[g].object].push_back(g);
  for (const auto& [object, wall_grids] : walls) {
    std::vector<const AssemblyGrid*> ptrs;
    Body b{object, {}, wall_grids.front(), std::vector<bool>(n, false)};
    for (std::size_t g : wall_grids) {
      ptrs.push_back(&assembly_.grids[g]);
      b.bounds[g] = true;
      if (assembly_.grids[g].motion != assembly_.grids[wall_grids.front()].motion)
        throw InputError(assembly_.source + ": the wall grids of object '" + object + "' move differently");
    }
    // A body that bounds every grid cuts no holes: its walls need not close (overlapping patches
    // of one object alone, their forces weighted by wall_weights).
    if (std::find(b.bounds.begin(), b.bounds.end(), false) == b.bounds.end()) continue;
    b.surface = BodySurface::from_walls(object.empty() ? std::string("(earth frame)") : object, ptrs, assembly_.source);
    bodies_.push_back(std::move(b));
  }
  for (std::size_t g = 0; g < n; ++g) {
    auto s = std::make_unique<GridState>();
    for (std::size_t h = 0; h < n; ++h)
      if (h != g && assembly_.grids[h].entry != assembly_.grids[g].entry) s->search_order.push_back(int(h));
    std::stable_sort(s->search_order.begin(), s->search_order.end(),
                     [&](int a, int b) { return locators_[a]->min_cell_measure() < locators_[b]->min_cell_measure(); });
    const StructuredBlock& b = assembly_.grids[g].block;
    s->measure.resize(b.point_count());
    const int nk = b.nk();
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < b.nj(); ++j)
        for (int i = 0; i < b.ni(); ++i) s->measure[b.index(i, j, k)] = float(locators_[g]->point_measure(i, j, k));
    state_.push_back(std::move(s));
  }
}

ConnectivityEngine::~ConnectivityEngine() = default;

namespace {

// Calls f(neighbour index) for the solver's stencil around (i, j, k): the 3x3x3 box and +-2 along
// each axis, wrapped across an O-grid seam; stops early when f returns true.
template <class F>
bool any_in_stencil(const StructuredBlock& b, bool periodic_j, int i, int j, int k, F f) {
  const int ni = b.ni(), nj = b.nj(), nk = b.nk();
  const int kr = b.is_planar() ? 0 : 1;
  auto visit = [&](int di, int dj, int dk) {
    int ii = i + di, jj = j + dj, kk = k + dk;
    if (ii < 0 || ii >= ni || kk < 0 || kk >= nk) return false;
    if (periodic_j) {
      jj = ((jj % (nj - 1)) + (nj - 1)) % (nj - 1);
    } else if (jj < 0 || jj >= nj) {
      return false;
    }
    return f(b.index(ii, jj, kk));
  };
  for (int dk = -kr; dk <= kr; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if ((di || dj || dk) && visit(di, dj, dk)) return true;
  if (visit(-2, 0, 0) || visit(2, 0, 0) || visit(0, -2, 0) || visit(0, 2, 0)) return true;
  return kr && (visit(0, 0, -2) || visit(0, 0, 2));
}

IJK cell_ijk(const GridLocator& l, std::uint32_t cell) {
  const int ci = l.cells(0), cj = l.cells(1);
  return {int(cell % ci), int((cell / ci) % cj), int(cell / (std::uint32_t(ci) * cj))};
}

std::uint32_t cell_number(const GridLocator& l, const IJK& c) {
  return std::uint32_t(c.i + l.cells(0) * (c.j + l.cells(1) * c.k));
}

}  // namespace

void ConnectivityEngine::cut_holes(const std::vector<RigidTransform>& t) {
  const std::size_t n = assembly_.grids.size();
  for (std::size_t g = 0; g < n; ++g) {
    const StructuredBlock& b = assembly_.grids[g].block;
    GridState& s = *state_[g];
    s.flags.assign(b.point_count(), 0);
    std::vector<std::pair<const BodySurface*, RigidTransform>> cutters;
    for (const Body& body : bodies_)
      if (!body.bounds[g]) cutters.emplace_back(&body.surface, t[body.frame_grid].inverse() * t[g]);
    const std::int64_t np = static_cast<std::int64_t>(b.point_count());
#pragma omp parallel for schedule(static)
    for (std::int64_t p = 0; p < np; ++p) {
      const Eigen::Vector3d x = b.point(std::size_t(p));
      for (const auto& [surface, to_body] : cutters)
        if (surface->contains(to_body.apply(x))) {
          s.flags[std::size_t(p)] |= kCut;
          break;
        }
    }
    // Mark the neighbourhood of the cut holes: those points need donors whatever the grids' sizes.
    const bool planar = b.is_planar();
    const int L = kNearHoleLayers, kr = planar ? 0 : L;
    for (int k = 0; k < b.nk(); ++k)
      for (int j = 0; j < b.nj(); ++j)
        for (int i = 0; i < b.ni(); ++i) {
          if (!(s.flags[b.index(i, j, k)] & kCut)) continue;
          const bool edge = any_in_stencil(b, assembly_.grids[g].periodic_j(), i, j, k,
                                           [&](std::size_t q) { return !(s.flags[q] & kCut); });
          if (!edge) continue;
          for (int dk = -kr; dk <= kr; ++dk)
            for (int dj = -L; dj <= L; ++dj)
              for (int di = -L; di <= L; ++di) {
                const int ii = i + di, kk = k + dk;
                int jj = j + dj;
                if (ii < 0 || ii >= b.ni() || kk < 0 || kk >= b.nk()) continue;
                if (assembly_.grids[g].periodic_j()) jj = ((jj % (b.nj() - 1)) + (b.nj() - 1)) % (b.nj() - 1);
                if (jj < 0 || jj >= b.nj()) continue;
                s.flags[b.index(ii, jj, kk)] |= kNearHole;
              }
        }
    // Fringe of the overset faces.
    const AssemblyGrid& grid = assembly_.grids[g];
    const int F = assembly_.fringe_layers;
    for (int k = 0; k < b.nk(); ++k)
      for (int j = 0; j < b.nj(); ++j)
        for (int i = 0; i < b.ni(); ++i) {
          const std::array<int, 6> depth{i, b.ni() - 1 - i, j, b.nj() - 1 - j, k, b.nk() - 1 - k};
          for (int f = 0; f < 6; ++f)
            if (grid.faces[f] == FaceKind::Overset && depth[f] < F) s.flags[b.index(i, j, k)] |= kMandatory;
        }
  }
}

void ConnectivityEngine::search_grid(std::size_t g, const std::vector<RigidTransform>& t) {
  const StructuredBlock& b = assembly_.grids[g].block;
  GridState& s = *state_[g];
  // Outside the domain is where no grid is: only an assembly with a grid that has no overset face
  // (a background, bounding the domain) has an outside; patches that only overlap one another
  // (a body covered by surface patches) cover the domain together, each point by one grid or more.
  const bool needs_cover = assembly_.grids[g].has_face(FaceKind::Overset) &&
                           std::any_of(assembly_.grids.begin(), assembly_.grids.end(), [](const AssemblyGrid& h) { return !h.has_face(FaceKind::Overset); });
  const double ratio = assembly_.finer_ratio;
  const std::array<bool, 6> physical = physical_faces(assembly_.grids[g]);
  std::vector<RigidTransform> to(assembly_.grids.size());
  const bool has_previous = !s.previous_start.empty();
  std::vector<RigidTransform> previous_to(assembly_.grids.size());
  for (int h : s.search_order) {
    to[h] = t[h].inverse() * t[g];
    if (has_previous) previous_to[h] = previous_transforms_[h].inverse() * previous_transforms_[g];
  }
  // A finer cell can take a point over only where its own grid computes: none of its corners is
  // in that grid's overset fringe or inside a body.
  auto serves = [&](int h, const IJK& cell) {
    const StructuredBlock& hb = assembly_.grids[h].block;
    const auto& hf = state_[h]->flags;
    const int corners = hb.is_planar() ? 4 : 8;
    for (int q = 0; q < corners; ++q) {
      const IJK corner = cell_corner(cell, q);
      if (hf[hb.index(corner.i, corner.j, corner.k)] & (kMandatory | kCut)) return false;
    }
    return true;
  };
  const std::int64_t lines = std::int64_t(b.nj()) * b.nk();
  const int nthreads = omp_get_max_threads();
  std::vector<std::vector<std::pair<std::size_t, Candidate>>> found(nthreads);
  std::vector<std::uint32_t> count(b.point_count() + 1, 0);
  std::size_t searches = 0;
#pragma omp parallel reduction(+ : searches)
  {
    auto& mine = found[omp_get_thread_num()];
    std::vector<IJK> last(assembly_.grids.size());
    std::vector<bool> has_last(assembly_.grids.size());
#pragma omp for schedule(dynamic, 8)
    for (std::int64_t line = 0; line < lines; ++line) {
      std::fill(has_last.begin(), has_last.end(), false);
      const int j = int(line % b.nj()), k = int(line / b.nj());
      for (int i = 0; i < b.ni(); ++i) {
        const std::size_t n = b.index(i, j, k);
        std::uint8_t& f = s.flags[n];
        if (f & kCut) continue;
        const Eigen::Vector3d x = b.point(n);
        const double measure = s.measure[n];
        const bool must = (f & (kMandatory | kNearHole)) != 0;
        // A point on a boundary of its grid may lie slightly outside another grid's chords of the same
        // boundary (overlapping patches of a concave surface): its donor cell is taken with slack.
        const bool on_boundary = (i == 0 && physical[IMin]) || (i == b.ni() - 1 && physical[IMax]) || (j == 0 && physical[JMin]) ||
                                 (j == b.nj() - 1 && physical[JMax]) || (k == 0 && physical[KMin]) || (k == b.nk() - 1 && physical[KMax]);
        bool covered = false;
        for (int h : s.search_order) {
          const GridLocator& loc = *locators_[h];
          const bool could_be_finer = loc.min_cell_measure() < ratio * measure;
          if (!must && !could_be_finer && !(needs_cover && !covered)) continue;
          const Eigen::Vector3d xh = to[h].apply(x);
          if (!loc.in_box(xh)) continue;
          const IJK* hint = has_last[h] ? &last[h] : nullptr;
          const Eigen::Vector3d* hint_xi = nullptr;
          IJK previous;
          Eigen::Vector3d previous_xi;
          double missed_by = -1;
          if (has_previous)
            for (std::uint32_t c = s.previous_start[n]; c < s.previous_start[n + 1]; ++c) {
              const Candidate& pc = s.previous[c];
              if (pc.grid != h) continue;
              if (pc.cell == kMiss) {
                missed_by = pc.measure;
                continue;
              }
              previous = cell_ijk(loc, pc.cell);
              previous_xi = pc.xi_vector();
              hint = &previous;
              hint_xi = &previous_xi;
            }
          if (missed_by >= 0) {
            // Last time the point was at least `missed_by` from every point of h; it has moved by
            // `shift` in h's frame since, so it is at least missed_by - shift away now.
            const double bound = missed_by - (xh - previous_to[h].apply(x)).norm();
            if (bound > loc.max_cell_diameter()) {
              mine.push_back({n, Candidate{kMiss, std::int16_t(h), float(bound), {0, 0, 0}}});
              ++count[n + 1];
              continue;
            }
          }
          ++searches;
          double nearest = -1;
          const auto hit = loc.locate(xh, hint, hint_xi, &nearest, on_boundary ? kBoundarySlack : 0.0);
          if (!hit) {
            if (nearest > 0) {
              mine.push_back({n, Candidate{kMiss, std::int16_t(h), std::nextafter(float(nearest), 0.0f), {0, 0, 0}}});
              ++count[n + 1];
            }
            continue;
          }
          last[h] = hit->cell;
          has_last[h] = true;
          covered = true;
          const double m = loc.cell_measure(hit->cell);
          if (m < ratio * measure && serves(h, hit->cell)) f |= kFiner;
          const std::array<float, 3> xi{float(hit->xi[0]), float(hit->xi[1]), float(hit->xi[2])};
          mine.push_back({n, Candidate{cell_number(loc, hit->cell), std::int16_t(h), float(m), xi}});
          ++count[n + 1];
        }
        if (needs_cover && !covered) f |= kUncovered;
      }
    }
  }
  stats_.searches += searches;
  std::partial_sum(count.begin(), count.end(), count.begin());
  s.candidates.resize(count.back());
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (const auto& mine : found)
    for (const auto& [n, c] : mine) s.candidates[fill[n]++] = c;
  s.start = std::move(count);
}

void ConnectivityEngine::search_donors(const std::vector<RigidTransform>& t) {
  for (std::size_t g = 0; g < assembly_.grids.size(); ++g) search_grid(g, t);
}

void ConnectivityEngine::set_statuses(std::size_t g) {
  const StructuredBlock& b = assembly_.grids[g].block;
  const bool periodic = assembly_.grids[g].periodic_j();
  GridState& s = *state_[g];
  const std::size_t np = b.point_count();
  s.status.resize(np);
  for (std::size_t n = 0; n < np; ++n) {
    std::uint8_t& f = s.flags[n];
    f = std::uint8_t(f & ~kHoleFringe);
    if ((f & (kCut | kGrown)) || ((f & kUncovered) && !(f & kMandatory)))
      s.status[n] = kHole;
    else if ((f & kMandatory) || ((f & kFiner) && !(f & kFinerOff)))
      s.status[n] = kReceptor;
    else
      s.status[n] = kField;
  }
  // Field points whose stencil reaches a hole become receptors; then receptors whose stencil
  // reaches no field point are holes. The stencil is symmetric, so the holes, far fewer than the
  // field points, mark their stencils (in parallel over k: each mark is the same 1, stored
  // atomically) and the marked field points convert. A seam's last line j = nj - 1 is its first
  // line's copy: no stencil wraps onto it, so it takes the first line's marks and marks nothing.
  const int nk = b.nk();
  s.near_hole.assign(np, 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < b.nj() - (periodic ? 1 : 0); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        if (s.status[b.index(i, j, k)] != kHole) continue;
        any_in_stencil(b, periodic, i, j, k, [&](std::size_t q) {
          std::atomic_ref<std::uint8_t>(s.near_hole[q]).store(1, std::memory_order_relaxed);
          return false;  // every neighbour
        });
      }
  if (periodic)
    for (int k = 0; k < nk; ++k)
      for (int i = 0; i < b.ni(); ++i) s.near_hole[b.index(i, b.nj() - 1, k)] = s.near_hole[b.index(i, 0, k)];
  const std::int64_t points = std::int64_t(np);
#pragma omp parallel for schedule(static)
  for (std::int64_t p = 0; p < points; ++p) {
    const std::size_t n = std::size_t(p);
    if (s.status[n] != kField || !s.near_hole[n]) continue;
    s.status[n] = kReceptor;
    s.flags[n] |= kHoleFringe;
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        const std::size_t n = b.index(i, j, k);
        // An overset-face point that no grid covers stays a receptor: it is an orphan, listed.
        if (s.status[n] != kReceptor || (s.flags[n] & kUncovered)) continue;
        if (!any_in_stencil(b, periodic, i, j, k, [&](std::size_t q) { return s.status[q] == kField; })) s.status[n] = kHole;
      }
  if (periodic)
    for (int k = 0; k < b.nk(); ++k)
      for (int i = 0; i < b.ni(); ++i) s.status[b.index(i, b.nj() - 1, k)] = s.status[b.index(i, 0, k)];
}

bool ConnectivityEngine::choose_donors(std::size_t g) {
  GridState& s = *state_[g];
  const std::size_t np = s.status.size();
  s.chosen.assign(np, -1);
  bool changed = false;
  const std::int64_t points = std::int64_t(np);
#pragma omp parallel for schedule(dynamic, 4096) reduction(|| : changed)
  for (std::int64_t p = 0; p < points; ++p) {
    const std::size_t n = std::size_t(p);
    if (s.status[n] != kReceptor) continue;
    int best = -1;
    std::pair<int, float> best_rank{2, 0.0f};
    for (std::uint32_t c = s.start[n]; c < s.start[n + 1]; ++c) {
      const Candidate& cand = s.candidates[c];
      if (cand.cell == kMiss) continue;
      const GridLocator& loc = *locators_[cand.grid];
      const StructuredBlock& hb = loc.block();
      const auto& hs = state_[cand.grid]->status;
      const IJK cell = cell_ijk(loc, cand.cell);
      const int corners = hb.is_planar() ? 4 : 8;
      bool hole = false, all_field = true;
      for (int q = 0; q < corners; ++q) {
        const IJK corner = cell_corner(cell, q);
        const std::int8_t st = hs[hb.index(corner.i, corner.j, corner.k)];
        hole = hole || st == kHole;
        all_field = all_field && st == kField;
      }
      if (hole) continue;
      const std::pair<int, float> rank{all_field ? 0 : 1, cand.measure};
      if (best < 0 || rank < best_rank) {
        best = int(c);
        best_rank = rank;
      }
    }
    s.chosen[n] = best;
    if (best >= 0) continue;
    std::uint8_t& f = s.flags[n];
    if (f & kMandatory) continue;  // an orphan
    if (f & kHoleFringe) {
      if (f & kNearHole) {
        f |= kGrown;
        changed = true;
      }
      continue;  // an orphan when the hole may not grow here
    }
    if ((f & kFiner) && !(f & kFinerOff)) {
      f |= kFinerOff;
      changed = true;
    }
  }
  return changed;
}

// A receptor's donor cell should hold field points only: a receptor corner is itself
// interpolated, so the receptor's value lags the field's (a chain; docs/flow-solver.md, known
// defect 10: at a moving grid's fringe the chains make the force noisy). Corners that are
// receptors only because a finer grid covers them (overlap minimisation) go back to field points;
// the next pass moves that grid's receptor band inward past them. Only from a donor grid at most
// kFreedDonorRatio coarser: a much coarser grid's points turned back would compute inside the fine
// grid, and as that grid moves they change roles a whole lattice plane at once (on
// cases/translating_sphere, a refinement box of h = 0.1 in a background of 0.4, ratio 64: 43
// points every eighth step, and drag bumps of 1.5 % against 0.9 % with its chains kept).
// Serial: it writes other grids' flags, and the receptors are few.
bool ConnectivityEngine::free_donor_corners(std::size_t g) {
  const GridState& s = *state_[g];
  bool changed = false;
  for (std::size_t n = 0; n < s.status.size(); ++n) {
    if (s.status[n] != kReceptor || s.chosen[n] < 0) continue;
    const Candidate& cand = s.candidates[std::size_t(s.chosen[n])];
    if (cand.measure > kFreedDonorRatio * s.measure[n]) continue;
    const GridLocator& loc = *locators_[cand.grid];
    const StructuredBlock& hb = loc.block();
    GridState& h = *state_[cand.grid];
    const IJK cell = cell_ijk(loc, cand.cell);
    const int corners = hb.is_planar() ? 4 : 8;
    for (int q = 0; q < corners; ++q) {
      const IJK corner = cell_corner(cell, q);
      const std::size_t c = hb.index(corner.i, corner.j, corner.k);
      std::uint8_t& f = h.flags[c];
      const bool by_overlap_only = (f & kFiner) && !(f & (kFinerOff | kMandatory | kHoleFringe | kUncovered));
      if (h.status[c] == kReceptor && by_overlap_only) {
        f |= kFinerOff;
        changed = true;
      }
    }
  }
  return changed;
}

bool ConnectivityEngine::decide() {
  constexpr int kMaxPasses = 16;
  bool changed = true;
  stats_.passes = 0;
  while (changed && stats_.passes < kMaxPasses) {
    for (std::size_t g = 0; g < assembly_.grids.size(); ++g) set_statuses(g);
    changed = false;
    for (std::size_t g = 0; g < assembly_.grids.size(); ++g) changed = choose_donors(g) || changed;
    for (std::size_t g = 0; g < assembly_.grids.size(); ++g) changed = free_donor_corners(g) || changed;
    ++stats_.passes;
  }
  return !changed;
}

DomainConnectivity ConnectivityEngine::collect(const std::vector<RigidTransform>& t, long long step, long long iteration) {
  DomainConnectivity d;
  d.step = step;
  d.iteration = iteration;
  d.transforms = t;
  stats_.grids.assign(assembly_.grids.size(), {});
  for (std::size_t g = 0; g < assembly_.grids.size(); ++g) {
    const StructuredBlock& b = assembly_.grids[g].block;
    const GridState& s = *state_[g];
    d.grid_names.push_back(b.name());
    d.dims.push_back(b.dims());
    d.iblank.emplace_back(s.status.begin(), s.status.end());
    GridCounts& c = stats_.grids[g];
    for (std::size_t n = 0; n < b.point_count(); ++n) {
      if (s.status[n] == kField) ++c.field;
      if (s.status[n] == kHole) ++c.holes;
      if (s.status[n] != kReceptor) continue;
      const IJK ijk = b.ijk(n);
      if (s.chosen[n] < 0) {
        ++c.orphans;
        d.orphans.push_back({int(g), ijk, t[g].apply(b.point(n))});
        continue;
      }
      ++c.receptors;
      const Candidate& cand = s.candidates[std::size_t(s.chosen[n])];
      Receptor r;
      r.grid = int(g);
      r.ijk = ijk;
      r.donor_grid = cand.grid;
      r.donor = cell_ijk(*locators_[cand.grid], cand.cell);
      r.size_ratio = cand.measure;
      r.weights = {cand.xi[0], cand.xi[1], cand.xi[2]};  // a start for the final iteration below
      d.receptors.push_back(r);
    }
  }
  // The weights, in parallel: the receptor's parametric point in its donor cell.
  std::vector<RigidTransform> inverse(t.size());
  for (std::size_t g = 0; g < t.size(); ++g) inverse[g] = t[g].inverse();
  const std::int64_t count = std::int64_t(d.receptors.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t q = 0; q < count; ++q) {
    Receptor& r = d.receptors[std::size_t(q)];
    const StructuredBlock& b = assembly_.grids[std::size_t(r.grid)].block;
    const GridLocator& loc = *locators_[std::size_t(r.donor_grid)];
    const Eigen::Vector3d x = b.point(r.ijk.i, r.ijk.j, r.ijk.k);
    const Eigen::Vector3d xh = inverse[std::size_t(r.donor_grid)].apply(t[std::size_t(r.grid)].apply(x));
    const Eigen::Vector3d start(r.weights[0], r.weights[1], r.weights[2]);
    const Inversion inv = invert_trilinear(loc.corners(r.donor), xh, &start);
    r.weights = trilinear_weights(inv.xi, b.is_planar());
    r.size_ratio /= locators_[std::size_t(r.grid)]->point_measure(r.ijk.i, r.ijk.j, r.ijk.k);
  }
  return d;
}

DomainConnectivity ConnectivityEngine::assemble(const std::vector<RigidTransform>& t, long long step, long long iteration) {
  if (t.size() != assembly_.grids.size())
    throw InputError(assembly_.source + ": " + std::to_string(t.size()) + " transforms for " +
                     std::to_string(assembly_.grids.size()) + " grids");
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = {};
  for (auto& s : state_) {
    s->previous_start.swap(s->start);
    s->previous.swap(s->candidates);
  }
  auto t1 = std::chrono::steady_clock::now();
  cut_holes(t);
  stats_.hole_cutting_seconds = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  search_donors(t);
  stats_.search_seconds = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  decide();
  stats_.decision_seconds = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  DomainConnectivity d = collect(t, step, iteration);
  stats_.weight_seconds = seconds_since(t1);
  stats_.total_seconds = seconds_since(t0);
  previous_transforms_ = t;
  return d;
}

DomainConnectivity assemble_once(const Assembly& assembly, AssemblyStats* stats) {
  ConnectivityEngine engine(assembly);
  DomainConnectivity d = engine.assemble(grid_transforms(assembly));
  if (stats) *stats = engine.last_stats();
  return d;
}

}  // namespace towtank::connectivity
