#include "solver/flow/wall_forces.hpp"

#include <Eigen/Geometry>

namespace towtank {

template <int D>
WallForce<D> wall_force(const DualMesh<D>& mesh, const std::array<const std::vector<double>*, D>& velocity, const std::vector<double>& p,
                        double reynolds, const std::vector<bool>& walls, const typename DualMesh<D>::Vector& c, const std::vector<double>* weights) {
  using Vector = typename DualMesh<D>::Vector;
  using Matrix = typename DualMesh<D>::Matrix;
  WallForce<D> f;
  const auto& faces = mesh.boundary_faces();
  for (std::size_t b = 0; b < faces.size(); ++b) {
    const auto& e = faces[b];
    if (!walls[static_cast<std::size_t>(e.patch)]) continue;
    const std::size_t n = e.node;
    const Vector S = weights ? Vector((*weights)[b] * e.area) : e.area;
    Matrix grad = Matrix::Zero();  // grad(v)_ab = d v_a / d x_b
    for (const auto& [m, w] : mesh.wall_gradient_stencil(n))
      for (int a = 0; a < D; ++a) grad.row(a) += (*velocity[static_cast<std::size_t>(a)])[m] * w.transpose();
    const Matrix tau = (grad + grad.transpose()) / reynolds;
    const Vector fp = p[n] * S, fv = -(tau * S);
    const Vector r = mesh.point(n) - c;
    f.pressure += fp;
    f.viscous += fv;
    if constexpr (D == 2) {
      f.moment_pressure += r.x() * fp.y() - r.y() * fp.x();
      f.moment_viscous += r.x() * fv.y() - r.y() * fv.x();
    } else {
      f.moment_pressure += r.cross(fp);
      f.moment_viscous += r.cross(fv);
    }
  }
  return f;
}

template WallForce<2> wall_force<2>(const DualMesh<2>&, const std::array<const std::vector<double>*, 2>&, const std::vector<double>&, double,
                                    const std::vector<bool>&, const Eigen::Vector2d&, const std::vector<double>*);
template WallForce<3> wall_force<3>(const DualMesh<3>&, const std::array<const std::vector<double>*, 3>&, const std::vector<double>&, double,
                                    const std::vector<bool>&, const Eigen::Vector3d&, const std::vector<double>*);

}  // namespace towtank
