#pragma once
// Linear systems through hypre's IJ interface (so that a system spans blocks and MPI ranks, and
// overset fringe rows can join it): Krylov methods preconditioned by BoomerAMG, with HMIS
// coarsening, ext+i interpolation, one aggressive level and hybrid Gauss-Seidel smoothing.
//   PCG for symmetric positive-definite systems (pressure), BiCGSTAB or GMRES otherwise (momentum).
// The AMG set-up is kept and reused while the caller says the matrix has not changed.
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <string>
#include <vector>

#include "solver/linear/sparse_matrix.hpp"

namespace towtank {

struct LinearSolveReport {
  int iterations = 0;
  double relative_residual = 0;
  bool converged = false;
};

class HypreSolver {
 public:
  enum class Method { PCG, BiCGSTAB, GMRES };
  struct Options {
    Method method = Method::PCG;
    double tolerance = 1e-8;  // relative residual
    int max_iterations = 200;
    double strong_threshold = 0.25;  // BoomerAMG; 0.5 suits 3D
  };

  HypreSolver(std::string name, Options options, MPI_Comm comm = MPI_COMM_WORLD);
  ~HypreSolver();
  HypreSolver(const HypreSolver&) = delete;
  HypreSolver& operator=(const HypreSolver&) = delete;

  // Solves A x = b (x holds the initial guess). `matrix_changed` false reuses the previous
  // matrix and its AMG hierarchy. Rows [first_row, first_row + A.rows()) are this rank's.
  LinearSolveReport solve(const SparseMatrix& a, const std::vector<double>& b, std::vector<double>& x,
                          bool matrix_changed = true, long first_row = 0);
  const std::string& name() const { return name_; }
  // BoomerAMG's strong threshold from the next solve whose matrix changed on.
  void set_strong_threshold(double t) { options_.strong_threshold = t; }
  // The relative residual of the solves from the next one on.
  void set_tolerance(double t);

 private:
  void destroy_matrix();
  void destroy_solver();
  std::string name_;
  Options options_;
  MPI_Comm comm_;
  HYPRE_IJMatrix matrix_ = nullptr;
  HYPRE_Solver solver_ = nullptr;   // Krylov
  HYPRE_Solver precond_ = nullptr;  // BoomerAMG
  std::size_t rows_ = 0;
  bool tolerance_changed_ = false;  // since the Krylov solver was told
};

}  // namespace towtank
