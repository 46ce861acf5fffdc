// Case-file checking: every problem is found before anything runs, each with file, line, column.
#include <catch2/catch.hpp>

#include "shared/config_schema.hpp"
#include "shared/error.hpp"

using namespace towtank;
using namespace towtank::config;
using Catch::Contains;

namespace {

SectionSpec schema() {
  SectionSpec flow;
  flow.keys = {real("reynolds", "Reynolds number").above(0).with_default(100.0),
               integer("steps", "time steps").at_least(1).at_most(1000).with_default(10LL),
               choice("scheme", {"upwind2", "upwind3"}, "convection scheme").with_default(std::string("upwind2")),
               boolean("steady", "pseudo-time marching").with_default(false),
               vector3("gravity", "gravity vector").with_default(Eigen::Vector3d(0, 0, -1))};
  SectionSpec shape;
  shape.keys = {choice("kind", {"circle", "square"}, "shape").required()};
  shape.selector = "kind";
  shape.variants["circle"] = {"a circle", {real("radius", "radius").above(0).required()}};
  shape.variants["square"] = {"a square", {real("side", "side").above(0).with_default(1.0)}};
  SectionSpec grid;
  grid.keys = {text("name", "grid name").required(), path("file", "grid file"), section("shape", shape, "generated shape")};
  grid.exactly_one_of = {{"file", "shape"}};
  grid.unique_in_list = {"name"};
  SectionSpec root;
  root.keys = {text("title", "title").required(), section("flow", flow, "flow"), section_list("grids", grid, "grids").items(1)};
  return root;
}

Section ok(const std::string& yaml) { return check(yaml, "case.yaml", schema(), "/cases/demo"); }

}  // namespace

TEST_CASE("a valid file gives typed values, defaults and resolved paths", "[config]") {
  const Section s = ok("title: demo\nflow:\n  reynolds: 2.5e6\n  gravity: [0, 0, -9.81]\n"
                       "grids:\n  - name: hull\n    file: grids/hull.x\n  - name: bg\n    shape: {kind: circle, radius: 2}\n");
  CHECK(s.get_text("title") == "demo");
  CHECK(s.section("flow").get_real("reynolds") == 2.5e6);
  CHECK(s.section("flow").get_int("steps") == 10);
  CHECK(s.section("flow").get_text("scheme") == "upwind2");
  CHECK_FALSE(s.section("flow").get_bool("steady"));
  CHECK(s.section("flow").get_vector("gravity") == Eigen::Vector3d(0, 0, -9.81));
  REQUIRE(s.list("grids").size() == 2);
  CHECK(s.list("grids")[0].get_path("file") == "/cases/demo/grids/hull.x");
  CHECK(s.list("grids")[1].section("shape").get_real("radius") == 2.0);
  CHECK(s.list("grids")[1].where("name").text() == "case.yaml:8:11");
  const Section defaults = ok("title: t\ngrids:\n  - {name: a, file: a.x}\n");
  CHECK(defaults.section("flow").get_real("reynolds") == 100.0);
}

TEST_CASE("unknown keys are named with line, column and a suggestion", "[config][errors]") {
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  reynold: 5\ngrids:\n  - {name: a, file: a.x}\n"),
                    Contains("case.yaml:3:3") && Contains("unknown key 'reynold'") && Contains("did you mean 'reynolds'") &&
                        Contains("nothing was run"));
}

TEST_CASE("wrong types and out-of-range values say what was allowed", "[config][errors]") {
  const std::string grids = "grids:\n  - {name: a, file: a.x}\n";
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  reynolds: fast\n" + grids), Contains("case.yaml:3:13") && Contains("real > 0") && Contains("'fast'"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  reynolds: -1\n" + grids), Contains("real > 0"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  steps: 2.5\n" + grids), Contains("case.yaml:3:10") && Contains("integer >= 1 <= 1000"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  steps: 5000\n" + grids), Contains("5000"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  scheme: upwind4\n" + grids), Contains("one of upwind2|upwind3"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  steady: maybe\n" + grids), Contains("boolean"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  gravity: [0, -1]\n" + grids), Contains("[x, y, z]"));
  CHECK_THROWS_WITH(ok("title: t\nflow:\n  reynolds: .nan\n" + grids), Contains("real > 0"));
  CHECK_THROWS_WITH(ok("title: t\nflow: 5\n" + grids), Contains("expected a section"));
}

TEST_CASE("missing, duplicated and conflicting keys: all errors reported together", "[config][errors]") {
  CHECK_THROWS_WITH(ok("grids:\n  - {name: a, file: a.x}\n"), Contains("required key 'title' is missing"));
  CHECK_THROWS_WITH(ok("title: t\ntitle: u\ngrids:\n  - {name: a, file: a.x}\n"), Contains("case.yaml:2:1") && Contains("given twice"));
  CHECK_THROWS_WITH(ok("title: t\ngrids:\n  - {name: a}\n"), Contains("one of the keys file, shape is needed"));
  CHECK_THROWS_WITH(ok("title: t\ngrids:\n  - {name: a, file: a.x, shape: {kind: square}}\n"), Contains("only one of the keys"));
  CHECK_THROWS_WITH(ok("title: t\ngrids:\n  - {name: a, file: a.x}\n  - {name: a, file: b.x}\n"),
                    Contains("name 'a' is already used by grids[0]"));
  CHECK_THROWS_WITH(ok("title: t\ngrids: []\n"), Contains("at least 1"));
  CHECK_THROWS_WITH(ok("title: t\ngrids:\n  - {name: a, shape: {kind: circle, side: 2}}\n"),
                    Contains("unknown key 'side'") && Contains("required key 'radius'"));
  try {
    ok("flow:\n  reynolds: 0\n  steps: 0\n  colour: red\ngrids:\n  - {name: a, file: a.x}\n");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("4 errors"));
    CHECK_THAT(m, Contains(":2:") && Contains(":3:") && Contains(":4:") && Contains("'title'"));
  }
}

TEST_CASE("YAML syntax errors carry line and column and missing files are named", "[config][errors]") {
  CHECK_THROWS_WITH(ok("title: [unclosed\ngrids: 3\n"), Contains("case.yaml:") && Contains("not valid YAML"));
  CHECK_THROWS_WITH(load_file("/nonexistent/case.yaml", schema()), Contains("/nonexistent/case.yaml") && Contains("cannot open"));
}

TEST_CASE("the printed schema documents every key with type, default and doc", "[config]") {
  const std::string d = describe(schema());
  for (const char* k : {"title:", "reynolds:", "steps:", "scheme:", "gravity:", "- grids:", "radius:", "side:"})
    CHECK(d.find(k) != std::string::npos);
  CHECK_THAT(d, Contains("integer >= 1 <= 1000, default 10 — time steps"));
  CHECK_THAT(d, Contains("# with kind: circle"));
  CHECK_THAT(d, Contains("# exactly one of: file, shape"));
}
