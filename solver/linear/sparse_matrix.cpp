#include "solver/linear/sparse_matrix.hpp"

namespace towtank {

void SparseMatrix::add(long col, double value) {
  for (std::size_t e = row_start_.back(); e < cols_.size(); ++e)
    if (cols_[e] == col) {
      vals_[e] += value;
      return;
    }
  cols_.push_back(col);
  vals_.push_back(value);
}

std::size_t SparseMatrix::find(std::size_t row, long col) const {
  for (std::size_t e = row_start_[row]; e < row_start_[row + 1]; ++e)
    if (cols_[e] == col) return e;
  return npos;
}

std::vector<double> SparseMatrix::multiply(const std::vector<double>& x) const {
  std::vector<double> y(rows(), 0.0);
  for (std::size_t r = 0; r < rows(); ++r)
    for (std::size_t e = row_start_[r]; e < row_start_[r + 1]; ++e) y[r] += vals_[e] * x[static_cast<std::size_t>(cols_[e])];
  return y;
}

}  // namespace towtank
