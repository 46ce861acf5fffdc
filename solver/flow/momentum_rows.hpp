// The assembled momentum rows of one outer iteration (IncompressibleFlow::Momentum): shared by
// the predictor (incompressible_flow.cpp) and the pressure correction (pressure_correction.cpp).
#pragma once

#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

// The momentum rows shared by all velocity components (same coefficients), with each
// component's right-hand side without the pressure gradient.
template <int D>
struct IncompressibleFlow<D>::Momentum {
  const SparseMatrix* matrix = nullptr;  // momentum_matrix_, refilled
  std::vector<double> diagonal;
  Components rhs;         // with the non-orthogonal diffusion below in it
  Components nonorthogonal;  // that part of rhs, from the velocity it was evaluated at
  double c1 = 0, c2 = 0;     // the time derivative's weights of v^n and v^(n-1)
};

}  // namespace towtank
