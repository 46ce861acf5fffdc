#pragma once
// The PISO corrector count of a time-accurate run, watched step by step (docs/flow-solver.md,
// known defect 11). The correctors stop once a correction changes the velocity by less than
// solver.corrector_tolerance; where their count then changes from one step to the next, the
// pressure changes by that last correction and the wall forces take a one-step outlier (on the
// oscillating cylinder's finest grid 0.21 of c_x on average, 0.0004 elsewhere). A run whose count
// keeps changing after its start is told so at its end, with the remedy:
// solver.corrector_pressure_tolerance.
#include <optional>
#include <string>
#include <vector>

namespace towtank {

class CorrectorCountWatch {
 public:
  // Changes at or before `warm_up_step` are the start's (an impulsive start takes up to
  // max_correctors for its first steps) and are not counted.
  explicit CorrectorCountWatch(long warm_up_step) : warm_up_step_(warm_up_step) {}
  void record(long step, int correctors);
  long changes() const { return changes_; }
  // The steps of the first few counted changes.
  const std::vector<long>& first_changes() const { return first_changes_; }
  // The warning for the end of the run when the count changed at least kChangesWorthSaying times
  // after the start; none otherwise. `case_file` is named in it.
  std::optional<std::string> advice(const std::string& case_file) const;

  static constexpr long kChangesWorthSaying = 3;

 private:
  long warm_up_step_;
  int last_ = 0;  // 0: no step recorded yet
  long changes_ = 0;
  int fewest_ = 0, most_ = 0;  // over the counted steps
  std::vector<long> first_changes_;
};

// The step up to which a run's corrector count changes are its start's: the first 20 steps or
// 5 % of its `steps`, whichever is more (counted from step 1, also for a restarted run).
long corrector_warm_up_step(long steps);

}  // namespace towtank
