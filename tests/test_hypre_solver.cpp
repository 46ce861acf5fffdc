#include <catch2/catch.hpp>

#include <cmath>

#include "solver/linear/hypre_solver.hpp"

using namespace towtank;

namespace {

// The 5-point Laplacian of an n x n grid of unknowns with zero values around it, times -1, plus
// `shift` on the diagonal: shift 0 is the Poisson equation, a large shift a diagonally dominant
// system like momentum's at CFL ~1 (its V/dt term).
SparseMatrix laplacian(int n, double shift) {
  SparseMatrix a(static_cast<std::size_t>(n * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const long k = j * n + i;
      if (j > 0) a.add(k - n, -1);
      if (i > 0) a.add(k - 1, -1);
      a.add(k, 4 + shift);
      if (i + 1 < n) a.add(k + 1, -1);
      if (j + 1 < n) a.add(k + n, -1);
      a.end_row();
    }
  return a;
}

// A smooth solution and its right-hand side b = A x.
std::vector<double> smooth_field(int n) {
  std::vector<double> x(static_cast<std::size_t>(n * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(j * n + i)] = std::sin(3.0 * (i + 1) / n) * std::cos(2.0 * (j + 1) / n) + 0.1 * i / n;
  return x;
}

double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

HypreSolver::Options options(HypreSolver::Preconditioner p, HypreSolver::Smoothing s, int max_iterations) {
  return {HypreSolver::Method::GMRES, 1e-10, max_iterations, 0.25, p, s};
}

}  // namespace

TEST_CASE("each preconditioner solves a diagonally dominant system to its tolerance", "[hypre]") {
  const int n = 65;
  const SparseMatrix a = laplacian(n, 4.0);
  const std::vector<double> exact = smooth_field(n), b = a.multiply(exact);
  for (const auto& [p, s] : {std::pair{HypreSolver::Preconditioner::Multigrid, HypreSolver::Smoothing::Symmetric},
                             std::pair{HypreSolver::Preconditioner::Multigrid, HypreSolver::Smoothing::ForwardBackward},
                             std::pair{HypreSolver::Preconditioner::OneLevel, HypreSolver::Smoothing::Symmetric}}) {
    HypreSolver solver("test", options(p, s, 100), MPI_COMM_SELF);
    std::vector<double> x(b.size(), 0.0);
    const LinearSolveReport r = solver.solve(a, b, x);
    CHECK(r.converged);
    CHECK(r.relative_residual <= 1e-10);
    // max |x - x*| <= |A^-1| |r| with |A^-1| <= 1 / (its smallest eigenvalue, above the shift 4).
    CHECK(largest_difference(x, exact) <= r.relative_residual * norm(b) / 4);
    CHECK(solver.active_preconditioner() == p);
    // One sweep is enough on this system: its iterations are few, as the V-cycle's are.
    CHECK(r.iterations <= 20);
  }
}

TEST_CASE("both V-cycle smoothings keep the Poisson iterations few", "[hypre]") {
  const int n = 129;
  const SparseMatrix a = laplacian(n, 0.0);
  const std::vector<double> exact = smooth_field(n), b = a.multiply(exact);
  int symmetric = 0, one_way = 0;
  for (auto s : {HypreSolver::Smoothing::Symmetric, HypreSolver::Smoothing::ForwardBackward}) {
    HypreSolver solver("test", options(HypreSolver::Preconditioner::Multigrid, s, 100), MPI_COMM_SELF);
    std::vector<double> x(b.size(), 0.0);
    const LinearSolveReport r = solver.solve(a, b, x);
    CHECK(r.converged);
    (s == HypreSolver::Smoothing::Symmetric ? symmetric : one_way) = r.iterations;
  }
  // The one-way sweeps do half the smoothing a cycle; they must not need twice the cycles.
  CHECK(symmetric <= 20);
  CHECK(one_way < 2 * symmetric);
}

TEST_CASE("a one-sweep solve that does not converge is done again with the V-cycle, which that matrix keeps", "[hypre]") {
  const int n = 129;
  const SparseMatrix a = laplacian(n, 0.0);  // Poisson: one Gauss-Seidel sweep needs hundreds of iterations
  const std::vector<double> exact = smooth_field(n), b = a.multiply(exact);
  HypreSolver solver("test", options(HypreSolver::Preconditioner::OneLevel, HypreSolver::Smoothing::Symmetric, 30), MPI_COMM_SELF);
  std::vector<double> x(b.size(), 0.0);
  const LinearSolveReport r = solver.solve(a, b, x);
  CHECK(r.converged);
  CHECK(r.relative_residual <= 1e-10);
  CHECK(r.iterations > 30);  // the 30 of the sweep, then the V-cycle's
  CHECK(solver.active_preconditioner() == HypreSolver::Preconditioner::Multigrid);
  // max |x - x*| <= |A^-1| |r|, |A^-1| = 1 / lambda_min = 1 / (8 sin^2(pi / (2 (n + 1)))).
  const double lambda_min = 8 * std::pow(std::sin(M_PI / (2 * (n + 1))), 2);
  CHECK(largest_difference(x, exact) <= r.relative_residual * norm(b) / lambda_min);
  // Another solve of the same matrix starts with the V-cycle.
  std::vector<double> y(b.size(), 0.0);
  const LinearSolveReport same = solver.solve(a, b, y, false);
  CHECK(same.converged);
  CHECK(same.iterations <= 20);
  // A changed matrix starts again with the preconditioner asked for (so that a step's solves do
  // not depend on the steps before it, and a restarted run repeats them).
  std::vector<double> z(b.size(), 0.0);
  const LinearSolveReport changed = solver.solve(a, b, z, true);
  CHECK(changed.converged);
  CHECK(changed.iterations > 30);
  solver.set_preconditioner(HypreSolver::Preconditioner::Multigrid);
  std::vector<double> w(b.size(), 0.0);
  CHECK(solver.solve(a, b, w, true).iterations <= 20);
}
