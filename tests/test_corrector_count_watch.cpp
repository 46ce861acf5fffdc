// The end-of-run warning about a corrector count that keeps changing (known defect 11).
#include <catch2/catch.hpp>

#include "solver/case_schema.hpp"
#include "solver/flow/corrector_count_watch.hpp"
#include "solver/flow/flow_case.hpp"

using namespace towtank;

TEST_CASE("the warm-up of the corrector count is 20 steps or 5 % of the run", "[correctors]") {
  CHECK(corrector_warm_up_step(250) == 20);
  CHECK(corrector_warm_up_step(400) == 20);
  CHECK(corrector_warm_up_step(5000) == 250);
}

TEST_CASE("an impulsive start's corrector counts are not a changing count", "[correctors]") {
  // cases/translating_cylinder at dt 0.01: 8, 8, 7, 8, 6, 3 and then 2 to the end.
  CorrectorCountWatch watch(corrector_warm_up_step(250));
  const int start[] = {8, 8, 8, 8, 8, 8, 8, 7, 7, 7, 8, 6, 6, 3, 2};
  long step = 0;
  for (const int c : start) watch.record(++step, c);
  while (step < 250) watch.record(++step, 2);
  CHECK(watch.changes() == 0);
  CHECK_FALSE(watch.advice("case.yaml").has_value());
}

TEST_CASE("a count that moves with the flow's phase is counted and advised against", "[correctors]") {
  CorrectorCountWatch watch(20);
  long step = 0;
  for (; step < 20; ++step) watch.record(step + 1, step < 4 ? 8 : 3);  // the start: not counted
  // 2, 3 and 4 correctors in turn, ten steps each: a change every tenth step from step 31 on.
  const int cycle[] = {2, 3, 4, 3};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 10; ++k) watch.record(++step, cycle[c % 4]);
  // step 21 goes from 3 to 2, then every tenth step changes: 21, 31, 41, ..., 91
  CHECK(watch.changes() == 8);
  CHECK(watch.first_changes() == std::vector<long>{21, 31, 41, 51, 61});
  const auto advice = watch.advice("cases/x/case.yaml");
  REQUIRE(advice.has_value());
  CHECK_THAT(*advice, Catch::Contains("changed 8 times after step 20"));
  CHECK_THAT(*advice, Catch::Contains("(2 to 4 correctors a step"));
  CHECK_THAT(*advice, Catch::Contains("the first changes at steps 21, 31, 41, 51, 61 of residuals.csv"));
  CHECK_THAT(*advice, Catch::Contains("solver.corrector_pressure_tolerance: 1.0e-2 in cases/x/case.yaml"));
}

TEST_CASE("fewer than three changes after the start are not worth a warning", "[correctors]") {
  CorrectorCountWatch watch(20);
  long step = 0;
  for (; step < 100; ++step) watch.record(step + 1, step + 1 == 50 ? 3 : 2);  // up at 50, down at 51
  CHECK(watch.changes() == 2);
  CHECK_FALSE(watch.advice("case.yaml").has_value());
  watch.record(++step, 3);
  CHECK(watch.changes() == 3);
  CHECK(watch.advice("case.yaml").has_value());
}

TEST_CASE("a restarted run counts its changes from its first step on", "[correctors]") {
  // Restarted at step 300 of 1000: the step before the restart is unknown, so step 300 is no change.
  CorrectorCountWatch watch(corrector_warm_up_step(1000));
  watch.record(300, 4);
  watch.record(301, 4);
  watch.record(302, 2);
  CHECK(watch.changes() == 1);
  CHECK(watch.first_changes() == std::vector<long>{302});
}

namespace {

FlowOptions options_of(const std::string& solver_lines) {
  const std::string yaml = "case: {name: demo}\ngrids:\n  - {name: g, generate: {kind: box, x_min: 0, x_max: 1, ni: 5, y_min: 0, y_max: 1, nj: 5, nk: 1}}\nflow: {reynolds: 100}\n"
                           "solver:\n" + solver_lines;
  return flow_options(config::check(yaml, "case.yaml", case_schema(), "/cases/demo"));
}

}  // namespace

TEST_CASE("the pressure rule is on in time-accurate runs and off in steady ones unless set", "[correctors]") {
  CHECK(options_of("  progress_every: 10\n").corrector_pressure_tolerance == kTimeAccurateCorrectorPressureTolerance);
  CHECK(options_of("  steady_tolerance: 1.0e-6\n").corrector_pressure_tolerance == 0.0);
  CHECK(options_of("  corrector_pressure_tolerance: 0\n").corrector_pressure_tolerance == 0.0);
  CHECK(options_of("  steady_tolerance: 1.0e-6\n  corrector_pressure_tolerance: 3.0e-2\n").corrector_pressure_tolerance == 3e-2);
}
