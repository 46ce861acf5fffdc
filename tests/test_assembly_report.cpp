// The connectivity report (suggar_like assemble / inspect): receptor chains, receptors whose
// donor cell puts weight on points that are receptors themselves, counted per grid with the
// largest share of weight on them, on a hand-made DCI whose answer is known.
#include <catch2/catch.hpp>

#include "suggar_like/assembly_report.hpp"

using namespace towtank;
using namespace towtank::connectivity;

namespace {

Receptor receptor(int grid, IJK at, int donor_grid, IJK donor, CellWeights w) {
  Receptor r;
  r.grid = grid, r.ijk = at, r.donor_grid = donor_grid, r.donor = donor, r.weights = w;
  return r;
}

// Two planar 3 x 3 grids. a: receptors at (0, 0) and (2, 2); b: a receptor at (1, 0).
// a(0, 0) takes 0.2 of its value from b(1, 0), a receptor; a(2, 2) only from field points;
// b(1, 0) all of it from a(0, 0): a chain of weight 1 (the two feed each other).
DomainConnectivity two_planar_grids() {
  DomainConnectivity d;
  d.grid_names = {"a", "b"};
  d.dims = {{3, 3, 1}, {3, 3, 1}};
  d.iblank = {std::vector<int>(9, kField), std::vector<int>(9, kField)};
  d.iblank[0][0] = d.iblank[0][8] = kReceptor;
  d.iblank[1][1] = kReceptor;
  d.receptors = {receptor(0, {0, 0, 0}, 1, {0, 0, 0}, {0.1, 0.2, 0.3, 0.4, 0, 0, 0, 0}),
                 receptor(0, {2, 2, 0}, 1, {1, 1, 0}, {0.25, 0.25, 0.25, 0.25, 0, 0, 0, 0}),
                 receptor(1, {1, 0, 0}, 0, {0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0})};
  return d;
}

}  // namespace

TEST_CASE("the report counts receptor chains and their largest weight on receptors", "[report]") {
  const DomainConnectivity d = two_planar_grids();
  const auto grids = report_grids(d);
  REQUIRE(grids.size() == 2);
  CHECK(grids[0].receptors == 2);
  CHECK(grids[0].chained == 1);
  CHECK(grids[0].receptor_weight_max == Approx(0.2).margin(1e-15));
  CHECK(grids[1].receptors == 1);
  CHECK(grids[1].chained == 1);
  CHECK(grids[1].receptor_weight_max == 1.0);
  CHECK_THAT(report_table(grids), Catch::Contains("chained") && Catch::Contains("on receptors"));
  CHECK_THAT(report_json(d, grids), Catch::Contains("\"chained\": 1, \"receptor_weight_max\": 1}"));
}

TEST_CASE("a receptor chain in space is seen through its upper corners and a zero weight makes none", "[report]") {
  DomainConnectivity d;
  d.grid_names = {"a", "b"};
  d.dims = {{2, 2, 2}, {2, 2, 2}};
  d.iblank = {std::vector<int>(8, kField), std::vector<int>(8, kField)};
  d.iblank[0][0] = kReceptor;
  d.iblank[0][1] = kReceptor;
  d.iblank[1][7] = kReceptor;  // b(1, 1, 1), the donor cell's last corner
  d.receptors = {receptor(0, {0, 0, 0}, 1, {0, 0, 0}, {0.05, 0.05, 0.1, 0.1, 0.1, 0.1, 0.2, 0.3}),
                 receptor(0, {1, 0, 0}, 1, {0, 0, 0}, {0.2, 0.2, 0.2, 0.2, 0.1, 0.1, 0.0, 0.0})};
  const auto grids = report_grids(d);
  CHECK(grids[0].chained == 1);
  CHECK(grids[0].receptor_weight_max == Approx(0.3).margin(1e-15));
  CHECK(grids[1].chained == 0);
  CHECK(grids[1].receptor_weight_max == 0);
}
