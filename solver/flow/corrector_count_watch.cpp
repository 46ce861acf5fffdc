#include "solver/flow/corrector_count_watch.hpp"

#include <algorithm>
#include <sstream>

namespace towtank {

void CorrectorCountWatch::record(long step, int correctors) {
  const int before = last_;
  last_ = correctors;
  if (step <= warm_up_step_ || before == 0) return;
  if (fewest_ == 0) fewest_ = most_ = before;
  fewest_ = std::min(fewest_, correctors);
  most_ = std::max(most_, correctors);
  if (correctors == before) return;
  ++changes_;
  if (first_changes_.size() < 5) first_changes_.push_back(step);
}

std::optional<std::string> CorrectorCountWatch::advice(const std::string& case_file) const {
  if (changes_ < kChangesWorthSaying) return std::nullopt;
  std::ostringstream out;
  out << "the PISO corrector count changed " << changes_ << " times after step " << warm_up_step_ << " (" << fewest_ << " to " << most_
      << " correctors a step; the first changes at steps";
  for (std::size_t k = 0; k < first_changes_.size(); ++k) out << (k ? ", " : " ") << first_changes_[k];
  out << " of residuals.csv): each change gives the forces a one-step outlier (docs/flow-solver.md, known defect 11). For a smooth force history set "
         "solver.corrector_pressure_tolerance: 1.0e-2 in "
      << case_file << ", or leave the key out (its default; on the oscillating cylinder 12 to 28 % more time a step)";
  return out.str();
}

long corrector_warm_up_step(long steps) { return std::max(20L, steps / 20); }

}  // namespace towtank
