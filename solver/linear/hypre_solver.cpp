#include "solver/linear/hypre_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

namespace towtank {
namespace {

void check(HYPRE_Int status, const std::string& what) {
  if (status != 0 && status != HYPRE_ERROR_CONV) {
    char text[256] = {0};
    HYPRE_DescribeError(status, text);
    HYPRE_ClearAllErrors();
    throw std::runtime_error("hypre: " + what + " failed (error " + std::to_string(status) + ": " + text + ")");
  }
}

// A hypre vector holding `values` for rows [first, first + n).
HYPRE_IJVector make_vector(MPI_Comm comm, long first, const std::vector<double>& values) {
  HYPRE_IJVector v;
  const auto lo = static_cast<HYPRE_BigInt>(first), hi = static_cast<HYPRE_BigInt>(first + static_cast<long>(values.size()) - 1);
  check(HYPRE_IJVectorCreate(comm, lo, hi, &v), "vector create");
  HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(v);
  std::vector<HYPRE_BigInt> rows(values.size());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = lo + static_cast<HYPRE_BigInt>(r);
  HYPRE_IJVectorSetValues(v, static_cast<HYPRE_Int>(values.size()), rows.data(), values.data());
  HYPRE_IJVectorAssemble(v);
  return v;
}

// hypre's ParCSR Krylov methods share one shape of API: one table per method.
struct KrylovApi {
  const char* name;
  HYPRE_Int (*create)(MPI_Comm, HYPRE_Solver*);
  HYPRE_Int (*destroy)(HYPRE_Solver);
  HYPRE_Int (*set_tolerance)(HYPRE_Solver, HYPRE_Real);
  HYPRE_Int (*set_max_iterations)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*set_preconditioner)(HYPRE_Solver, HYPRE_PtrToParSolverFcn, HYPRE_PtrToParSolverFcn, HYPRE_Solver);
  HYPRE_Int (*setup)(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector);
  HYPRE_Int (*solve)(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector);
  HYPRE_Int (*iterations)(HYPRE_Solver, HYPRE_Int*);
  HYPRE_Int (*residual)(HYPRE_Solver, HYPRE_Real*);
};

const KrylovApi& krylov(HypreSolver::Method m) {
  static const KrylovApi pcg{"PCG", HYPRE_ParCSRPCGCreate, HYPRE_ParCSRPCGDestroy, HYPRE_ParCSRPCGSetTol, HYPRE_ParCSRPCGSetMaxIter,
                             HYPRE_ParCSRPCGSetPrecond, HYPRE_ParCSRPCGSetup, HYPRE_ParCSRPCGSolve, HYPRE_ParCSRPCGGetNumIterations,
                             HYPRE_ParCSRPCGGetFinalRelativeResidualNorm};
  static const KrylovApi bicgstab{"BiCGSTAB", HYPRE_ParCSRBiCGSTABCreate, HYPRE_ParCSRBiCGSTABDestroy, HYPRE_ParCSRBiCGSTABSetTol,
                                  HYPRE_ParCSRBiCGSTABSetMaxIter, HYPRE_ParCSRBiCGSTABSetPrecond, HYPRE_ParCSRBiCGSTABSetup,
                                  HYPRE_ParCSRBiCGSTABSolve, HYPRE_ParCSRBiCGSTABGetNumIterations,
                                  HYPRE_ParCSRBiCGSTABGetFinalRelativeResidualNorm};
  static const KrylovApi gmres{"GMRES", HYPRE_ParCSRGMRESCreate, HYPRE_ParCSRGMRESDestroy, HYPRE_ParCSRGMRESSetTol,
                               HYPRE_ParCSRGMRESSetMaxIter, HYPRE_ParCSRGMRESSetPrecond, HYPRE_ParCSRGMRESSetup, HYPRE_ParCSRGMRESSolve,
                               HYPRE_ParCSRGMRESGetNumIterations, HYPRE_ParCSRGMRESGetFinalRelativeResidualNorm};
  switch (m) {
    case HypreSolver::Method::PCG: return pcg;
    case HypreSolver::Method::BiCGSTAB: return bicgstab;
    case HypreSolver::Method::GMRES: return gmres;
  }
  return gmres;
}

}  // namespace

HypreSolver::HypreSolver(std::string name, Options options, MPI_Comm comm) : name_(std::move(name)), options_(options), comm_(comm) {}

HypreSolver::~HypreSolver() {
  destroy_solver();
  destroy_matrix();
}

void HypreSolver::destroy_matrix() {
  if (matrix_) HYPRE_IJMatrixDestroy(matrix_);
  matrix_ = nullptr;
}

void HypreSolver::destroy_solver() {
  if (solver_) krylov(options_.method).destroy(solver_);
  if (precond_) HYPRE_BoomerAMGDestroy(precond_);
  solver_ = precond_ = nullptr;
}

LinearSolveReport HypreSolver::solve(const SparseMatrix& a, const std::vector<double>& b, std::vector<double>& x, bool matrix_changed,
                                     long first_row) {
  if (b.size() != a.rows() || x.size() != a.rows())
    throw std::invalid_argument("HypreSolver '" + name_ + "': matrix, right-hand side and solution sizes differ");
  const auto lo = static_cast<HYPRE_BigInt>(first_row), hi = static_cast<HYPRE_BigInt>(first_row + static_cast<long>(a.rows()) - 1);
  HYPRE_ClearAllErrors();  // hypre's error flag is global and sticky
  // A zero right-hand side (on every rank) has the zero solution, and no relative residual to converge.
  int nonzero = std::any_of(b.begin(), b.end(), [](double v) { return v != 0.0; }) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &nonzero, 1, MPI_INT, MPI_MAX, comm_);
  if (!nonzero) {
    std::fill(x.begin(), x.end(), 0.0);
    if (matrix_changed) destroy_solver(), destroy_matrix();
    return {0, 0.0, true};
  }
  if (matrix_changed || !matrix_ || rows_ != a.rows()) {
    destroy_solver();
    destroy_matrix();
    active_ = options_.preconditioner;
    rows_ = a.rows();
    check(HYPRE_IJMatrixCreate(comm_, lo, hi, lo, hi, &matrix_), "matrix create");
    HYPRE_IJMatrixSetObjectType(matrix_, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(a.rows());
    for (std::size_t r = 0; r < a.rows(); ++r) sizes[r] = static_cast<HYPRE_Int>(a.row_start()[r + 1] - a.row_start()[r]);
    check(HYPRE_IJMatrixSetRowSizes(matrix_, sizes.data()), "matrix row sizes");
    check(HYPRE_IJMatrixInitialize(matrix_), "matrix initialise");
    std::vector<HYPRE_BigInt> rows(a.rows()), cols(a.cols().begin(), a.cols().end());
    for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = lo + static_cast<HYPRE_BigInt>(r);
    check(HYPRE_IJMatrixSetValues(matrix_, static_cast<HYPRE_Int>(a.rows()), sizes.data(), rows.data(), cols.data(), a.values().data()),
          "matrix values");
    check(HYPRE_IJMatrixAssemble(matrix_), "matrix assemble");
  }
  HYPRE_ParCSRMatrix parcsr;
  HYPRE_IJMatrixGetObject(matrix_, reinterpret_cast<void**>(&parcsr));
  HYPRE_IJVector bv = make_vector(comm_, first_row, b), xv = make_vector(comm_, first_row, x), rv = make_vector(comm_, first_row, b);
  HYPRE_ParVector bp, xp, rp;
  HYPRE_IJVectorGetObject(bv, reinterpret_cast<void**>(&bp));
  HYPRE_IJVectorGetObject(xv, reinterpret_cast<void**>(&xp));
  HYPRE_IJVectorGetObject(rv, reinterpret_cast<void**>(&rp));
  // An initial guess that already solves the system (a steady state) needs no iteration, and
  // some Krylov methods break down on it. The matrix is kept: a later call that reuses it sets
  // up its solver then.
  HYPRE_Real b_dot = 0, r_dot = 0;
  HYPRE_ParCSRMatrixMatvec(-1.0, parcsr, xp, 1.0, rp);  // r = b - A x
  HYPRE_ParVectorInnerProd(bp, bp, &b_dot);
  HYPRE_ParVectorInnerProd(rp, rp, &r_dot);
  HYPRE_IJVectorDestroy(rv);
  const double b_norm = std::sqrt(b_dot), r0 = std::sqrt(r_dot);
  if (r0 <= options_.tolerance * b_norm) {
    HYPRE_IJVectorDestroy(bv);
    HYPRE_IJVectorDestroy(xv);
    return {0, r0 / b_norm, true};
  }

  auto [iterations, residual] = iterate(parcsr, bp, xp);
  if (residual > options_.tolerance * 1.0000001 && active_ == Preconditioner::OneLevel) {
    if (!fallback_told_)
      spdlog::warn("the {} solve did not converge in {} iterations with one Gauss-Seidel sweep as preconditioner (relative residual {:.2e}, "
                   "tolerance {:.1e}): it is done again with the AMG V-cycle (said once; the solve still goes to its tolerance)",
                   name_, iterations, residual, options_.tolerance);
    fallback_told_ = true;
    active_ = Preconditioner::Multigrid;
    destroy_solver();
    const auto [more, final_residual] = iterate(parcsr, bp, xp);
    iterations += more, residual = final_residual;
  }
  std::vector<HYPRE_BigInt> rows(x.size());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = lo + static_cast<HYPRE_BigInt>(r);
  check(HYPRE_IJVectorGetValues(xv, static_cast<HYPRE_Int>(x.size()), rows.data(), x.data()), name_ + " solution");
  HYPRE_IJVectorDestroy(bv);
  HYPRE_IJVectorDestroy(xv);
  return {iterations, residual, residual <= options_.tolerance * 1.0000001 || iterations == 0};
}

void HypreSolver::create_preconditioner() {
  HYPRE_BoomerAMGCreate(&precond_);
  HYPRE_BoomerAMGSetCoarsenType(precond_, 10);  // HMIS
  HYPRE_BoomerAMGSetInterpType(precond_, 6);    // ext+i
  HYPRE_BoomerAMGSetAggNumLevels(precond_, 1);
  HYPRE_BoomerAMGSetRelaxType(precond_, 6);  // hybrid symmetric Gauss-Seidel (on the coarsest level too)
  HYPRE_BoomerAMGSetNumSweeps(precond_, 1);
  if (active_ == Preconditioner::OneLevel) {
    HYPRE_BoomerAMGSetMaxLevels(precond_, 1);  // the fine level is the coarsest: one sweep of its smoother
  } else if (options_.smoothing == Smoothing::ForwardBackward) {
    HYPRE_BoomerAMGSetCycleRelaxType(precond_, 3, 1);  // hybrid Gauss-Seidel forward, on the way down
    HYPRE_BoomerAMGSetCycleRelaxType(precond_, 4, 2);  // and backward on the way up
  }
  HYPRE_BoomerAMGSetStrongThreshold(precond_, options_.strong_threshold);
  HYPRE_BoomerAMGSetTol(precond_, 0.0);
  HYPRE_BoomerAMGSetMaxIter(precond_, 1);
  HYPRE_BoomerAMGSetPrintLevel(precond_, 0);
}

std::pair<int, double> HypreSolver::iterate(HYPRE_ParCSRMatrix a, HYPRE_ParVector b, HYPRE_ParVector x) {
  const KrylovApi& k = krylov(options_.method);
  if (solver_ == nullptr) {
    create_preconditioner();
    k.create(comm_, &solver_);
    k.set_max_iterations(solver_, options_.max_iterations);
    if (options_.method == Method::PCG) HYPRE_ParCSRPCGSetTwoNorm(solver_, 1);
    if (options_.method == Method::GMRES) HYPRE_ParCSRGMRESSetKDim(solver_, 30);
    k.set_preconditioner(solver_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, precond_);
    check(k.setup(solver_, a, b, x), name_ + " " + k.name + " setup");
  }
  k.set_tolerance(solver_, options_.tolerance);  // (set_tolerance may have changed it since the set-up)
  check(k.solve(solver_, a, b, x), name_ + " " + k.name + " solve");
  HYPRE_Int iterations = 0;
  HYPRE_Real residual = 0;
  k.iterations(solver_, &iterations);
  k.residual(solver_, &residual);
  return {static_cast<int>(iterations), residual};
}

}  // namespace towtank
