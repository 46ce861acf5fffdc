#pragma once
// Force and moment of the fluid on walls, Eqs. (40)-(41) of the seed paper without the
// free-surface terms (per unit span in 2D):
//   F = sum over wall nodes of [ p S - tau . S ],   tau = (grad v + grad v^T) / Re,
//   M = sum of (r - r_c) x dF   (in 2D its z component),
// with S the node's outward boundary area (it points from the fluid into the wall; the body's
// normal into the fluid is -S). The pressure part is exact for pressures linear along straight
// sides, the viscous part for velocities quadratic along the grid lines leaving the wall (the
// velocity gradient at the wall node from three-point one-sided differences, second order).
// Coefficients, in the project's units: 2D C = F / (1/2 U0^2 L_ref), C_m = M_z / (1/2 U0^2 L_ref^2);
// 3D C = F / (1/2 U0^2 A_ref), C_m = M / (1/2 U0^2 A_ref L_ref).
#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <vector>

#include "solver/mesh/dual_mesh.hpp"

namespace towtank {

template <int D>
struct WallForce {
  using Vector = Eigen::Matrix<double, D, 1>;
  using Moment = std::conditional_t<D == 2, double, Eigen::Vector3d>;  // about the moment centre (+z in 2D)
  Vector pressure = Vector::Zero();
  Vector viscous = Vector::Zero();
  Moment moment_pressure{}, moment_viscous{};
  WallForce() {
    if constexpr (D == 3) moment_pressure.setZero(), moment_viscous.setZero();
  }
  Vector total() const { return pressure + viscous; }
  Moment moment() const { return moment_pressure + moment_viscous; }
};
using WallForce2d = WallForce<2>;
using WallForce3d = WallForce<3>;

// `walls[patch]`: whether the patch (2D per block: imin, imax, jmin, jmax, kmin, kmax) is
// counted. A node shared by two counted patches contributes its area on each.
// `velocity`: the D components' nodal fields. `weights`, when given, scales each boundary face
// (mesh.boundary_faces() order): the share of its area that counts where walls overlap
// (connectivity::wall_weights; solver/overset/overlapping_walls.hpp).
template <int D>
WallForce<D> wall_force(const DualMesh<D>& mesh, const std::array<const std::vector<double>*, D>& velocity, const std::vector<double>& p,
                        double reynolds, const std::vector<bool>& walls, const typename DualMesh<D>::Vector& moment_centre,
                        const std::vector<double>* weights = nullptr);

inline WallForce2d wall_force(const DualMesh2d& mesh, const std::vector<double>& u, const std::vector<double>& v, const std::vector<double>& p,
                              double reynolds, const std::vector<bool>& walls, const Eigen::Vector2d& moment_centre) {
  return wall_force<2>(mesh, {&u, &v}, p, reynolds, walls, moment_centre);
}

}  // namespace towtank
