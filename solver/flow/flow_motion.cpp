// The flow solver on moving grids (docs/flow-solver.md, "Moving grids"): the grid velocity and
// the grid fluxes of rigidly moving blocks (Eqs. 57-58), and the Laplace fill of the hole points
// (Eq. 56). Convection with the relative flux F_f - G_f is in incompressible_flow.cpp
// (assemble_momentum), the moving walls in flow_boundaries.cpp.
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/error.hpp"
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

namespace {

template <int D>
Eigen::Vector3d in_space(const Eigen::Matrix<double, D, 1>& x) {
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  y.head<D>() = x;
  return y;
}

const char* kind_name(BoundaryKind k) {
  switch (k) {
    case BoundaryKind::Inlet: return "an inlet";
    case BoundaryKind::Outlet: return "an outlet";
    case BoundaryKind::Slip: return "a slip side";
    case BoundaryKind::FarField: return "a far field";
    default: return "a wall";
  }
}

}  // namespace

template <int D>
typename IncompressibleFlow<D>::Vector IncompressibleFlow<D>::grid_velocity_at(std::size_t k) const {
  if (block_motion_.empty()) return Vector::Zero();
  return block_motion_[static_cast<std::size_t>(mesh_.owner_block(k))].at(in_space<D>(mesh_.point(k))).template head<D>();
}

// The solver's copies of the mesh's geometry that turn with it (its gradient weights); the rest
// (cut faces, the Rhie-Chow terms, slip normals) is rebuilt by setup_equations.
template <int D>
void IncompressibleFlow<D>::refresh_geometry() {
  for (std::size_t k = 0; k < mesh_.nodes(); ++k) gradient_stencils_[k] = mesh_.gradient_stencil(k);
}

template <int D>
void IncompressibleFlow<D>::move_grids(std::vector<GridVelocity> per_block, std::optional<OversetNodes> connectivity) {
  if (per_block.size() != static_cast<std::size_t>(mesh_.block_count()))
    throw std::invalid_argument("move_grids: " + std::to_string(per_block.size()) + " grid velocities for " + std::to_string(mesh_.block_count()) + " blocks");
  const bool any = std::any_of(per_block.begin(), per_block.end(), [](const GridVelocity& g) { return g.moving(); });
  for (const auto& e : mesh_.boundary_faces()) {
    const BoundaryCondition<D>& bc = patches_[static_cast<std::size_t>(e.patch)];
    if (per_block[static_cast<std::size_t>(e.patch / Mesh::sides)].moving() && bc.kind != BoundaryKind::Wall && bc.kind != BoundaryKind::Overset)
      throw InputError("moving grids: side " + mesh_.patch_name(e.patch) + " is " + kind_name(bc.kind) +
                       ", but its grid moves; a moving grid's sides are walls, overset sides or joined to its own blocks "
                       "(put the inlet, outlet or far field on a grid that stays)");
  }
  if (any && opt_.local_viscous_number > 0)
    throw InputError("moving grids: solver.local_time_step gives each node its own pseudo-time step, which only a steady run on fixed "
                     "grids may have; remove it (or set it to 0) for a run whose grids move");
  block_motion_ = any ? std::move(per_block) : std::vector<GridVelocity>{};
  grid_flux_.clear(), grid_flux_b_.clear();
  if (any) {
    // G_f = v_g(midpoint) . S + trace(grad(v_g) M): exact for the rigid (linear) field on the
    // dual faces' planar pieces, so sum_f G_f = integral of div v_g = 0 over each dual cell.
    for (const auto& f : mesh_.faces()) {
      const int ba = mesh_.owner_block(f.a), bb = mesh_.owner_block(f.b);
      const GridVelocity &g = block_motion_[static_cast<std::size_t>(ba)], &h = block_motion_[static_cast<std::size_t>(bb)];
      const Eigen::Vector3d expected = g.velocity + g.omega.cross(h.centre - g.centre);  // g's field at h's centre
      if (ba != bb && ((h.velocity - expected).norm() > 1e-12 * (1 + expected.norm()) || (h.omega - g.omega).norm() > 1e-12 * (1 + g.omega.norm())))
        throw std::invalid_argument("move_grids: blocks '" + mesh_.block_name(ba) + "' and '" + mesh_.block_name(bb) +
                                    "' share nodes, so they need one rigid grid velocity");
      const Eigen::Matrix<double, D, D> w = g.gradient().template topLeftCorner<D, D>();
      grid_flux_.push_back(g.at(in_space<D>(f.midpoint)).template head<D>().dot(f.area) + (w * f.moment).trace());
    }
    for (const auto& e : mesh_.boundary_faces()) {
      const GridVelocity& g = block_motion_[static_cast<std::size_t>(mesh_.owner_block(e.node))];
      const Eigen::Matrix<double, D, D> w = g.gradient().template topLeftCorner<D, D>();
      grid_flux_b_.push_back(g.at(in_space<D>(mesh_.point(e.node))).template head<D>().dot(e.area) + (w * e.moment).trace());
    }
  }
  refresh_geometry();
  if (!connectivity) {
    setup_equations();
    return;
  }
  role_changes_ = {};
  std::vector<std::size_t> new_receptors;
  for (std::size_t k = 0; k < mesh_.nodes(); ++k) {
    const bool was = overset_.role[k] == NodeRole::Hole, is = connectivity->role[k] == NodeRole::Hole;
    role_changes_.uncovered += was && !is;
    role_changes_.covered += !was && is;
    if (overset_.role[k] == NodeRole::Field && connectivity->role[k] == NodeRole::Receptor) {
      ++role_changes_.new_receptors;
      if (part_->owns(k)) new_receptors.push_back(k);
    }
  }
  set_overset(std::move(*connectivity));
  measure_new_receptor_jump(new_receptors);
  // Before the first step the receptors take their donors' values where the grids start (after
  // that, a step's receptor rows give them; see step()).
  if (steps_ == 0 && block_motion_.empty()) interpolate_receptors(vel_);
}

// RoleChanges::new_receptor_jump: the velocity the receptor rows will impose at the points that
// were field points a step ago, against the velocity they had (collective).
template <int D>
void IncompressibleFlow<D>::measure_new_receptor_jump(const std::vector<std::size_t>& owned_new_receptors) {
  Components interpolated = vel_;
  interpolate_receptors(interpolated);
  double jump = 0;
  for (std::size_t k : owned_new_receptors)
    for (int c = 0; c < D; ++c) jump = std::max(jump, std::abs(interpolated[c][k] - vel_[c][k]));
  MPI_Allreduce(MPI_IN_PLACE, &jump, 1, MPI_DOUBLE, MPI_MAX, comm_);
  role_changes_.new_receptor_jump = jump;
}

// Eq. (56): lap(phi) = 0 at the hole points, for each velocity component and the pressure,
// with the values of the points that are not holes as Dirichlet data and zero gradient on the
// domain's boundary (no boundary term). Row of hole k: sum_f alpha_f (phi_k - phi_m) over its
// faces, plus 1e-6 of that diagonal times (phi_k - its value before), which keeps a hole region
// with no other point next to it (nothing to take values from) where it was. The system is over
// the holes only, symmetric positive definite (Dirichlet neighbours on the right-hand side), and
// factorised once for all variables (sparse Cholesky). Every rank solves all of it from the
// gathered fields, so the fill is the same on any number of ranks.
template <int D>
void IncompressibleFlow<D>::fill_holes() {
  const std::size_t n = mesh_.nodes();
  std::vector<std::size_t> index(n, SparseMatrix::npos), holes;
  for (std::size_t k = 0; k < n; ++k)
    if (overset_.role[k] == NodeRole::Hole) index[k] = holes.size(), holes.push_back(k);
  if (holes.empty()) return;
  gather_fields();  // collective: the Dirichlet data may be any rank's
  std::vector<double> diagonal(holes.size(), 0.0);
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<std::vector<std::pair<std::size_t, double>>> fixed(holes.size());
  for (std::size_t f = 0; f < mesh_.faces().size(); ++f) {
    const auto& face = mesh_.faces()[f];
    for (auto [k, m] : {std::pair{face.a, face.b}, std::pair{face.b, face.a}}) {
      if (index[k] == SparseMatrix::npos) continue;
      diagonal[index[k]] += alpha_[f];
      if (index[m] != SparseMatrix::npos) entries.emplace_back(static_cast<int>(index[k]), static_cast<int>(index[m]), -alpha_[f]);
      else fixed[index[k]].push_back({m, alpha_[f]});
    }
  }
  constexpr double kKeep = 1e-6;
  for (std::size_t h = 0; h < holes.size(); ++h) entries.emplace_back(static_cast<int>(h), static_cast<int>(h), (1 + kKeep) * diagonal[h]);
  Eigen::SparseMatrix<double> a(static_cast<long>(holes.size()), static_cast<long>(holes.size()));
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("the hole fill (Eq. 56): the factorisation failed at step " + std::to_string(steps_ + 1));
  std::vector<std::vector<double>*> variables{&p_};
  for (auto& c : vel_) variables.push_back(&c);
  for (std::vector<double>* phi : variables) {
    Eigen::VectorXd b(static_cast<long>(holes.size()));
    for (std::size_t h = 0; h < holes.size(); ++h) {
      double sum = kKeep * diagonal[h] * (*phi)[holes[h]];
      for (const auto& [m, w] : fixed[h]) sum += w * (*phi)[m];
      b[static_cast<long>(h)] = sum;
    }
    const Eigen::VectorXd x = ldlt.solve(b);
    for (std::size_t h = 0; h < holes.size(); ++h) (*phi)[holes[h]] = x[static_cast<long>(h)];
  }
}

// This file's members of both instantiations (the class is instantiated in incompressible_flow.cpp).
#define TOWTANK_MOTION_MEMBERS(D)                                                                                   \
  template IncompressibleFlow<D>::Vector IncompressibleFlow<D>::grid_velocity_at(std::size_t) const;               \
  template void IncompressibleFlow<D>::refresh_geometry();                                                          \
  template void IncompressibleFlow<D>::move_grids(std::vector<GridVelocity>, std::optional<OversetNodes>);         \
  template void IncompressibleFlow<D>::fill_holes();                                                                \
  template void IncompressibleFlow<D>::measure_new_receptor_jump(const std::vector<std::size_t>&);
TOWTANK_MOTION_MEMBERS(2)
TOWTANK_MOTION_MEMBERS(3)
#undef TOWTANK_MOTION_MEMBERS

}  // namespace towtank
