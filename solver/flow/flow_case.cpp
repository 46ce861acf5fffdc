#include "solver/flow/flow_case.hpp"

#include <algorithm>
#include <sstream>

#include "shared/error.hpp"
#include "solver/flow/field_expression.hpp"

namespace towtank {

namespace {
const std::vector<std::string> kSideNames = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};

// "imin" (a one-block grid) or "<block>.imin": the side's part, checked before the grid is known.
std::string side_problem(const std::string& text) {
  const std::string side = text.substr(text.find_last_of('.') == std::string::npos ? 0 : text.find_last_of('.') + 1);
  if (std::find(kSideNames.begin(), kSideNames.end(), side) == kSideNames.end())
    return "'" + text + "' is not a side: one of imin|imax|jmin|jmax (kmin|kmax in 3D), or <block>.<side> on a grid of several blocks";
  return "";
}

// The patch a side names among these blocks (2 `dimension` sides each); fails naming the entry
// (file:line) when there is none.
int patch_of(const config::Section& entry, const std::string& key, const std::string& text, const std::vector<std::string>& blocks, int dimension) {
  const auto dot = text.find_last_of('.');
  const std::string side = text.substr(dot == std::string::npos ? 0 : dot + 1);
  const int s = static_cast<int>(std::find(kSideNames.begin(), kSideNames.end(), side) - kSideNames.begin());
  if (s >= 2 * dimension) entry.fail(key, "'" + text + "': the grid is planar (2D): its blocks have no side " + side);
  if (dot == std::string::npos) {
    if (blocks.size() != 1)
      entry.fail(key, "'" + text + "': this grid has " + std::to_string(blocks.size()) + " blocks; name the block, as in " + blocks[0] + "." + side);
    return s;
  }
  const std::string block = text.substr(0, dot);
  std::string known;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b] == block)
      return dimension == 2 ? DualMesh2d::patch(static_cast<int>(b), static_cast<Side>(s)) : DualMesh3d::patch(static_cast<int>(b), static_cast<Side>(s));
    known += (b ? ", " : "") + blocks[b];
  }
  entry.fail(key, "'" + text + "': no block '" + block + "' (the blocks are " + known + ")");
}

template <int D>
int patch_of(const config::Section& entry, const std::string& key, const std::string& text, const DualMesh<D>& mesh) {
  std::vector<std::string> names;
  for (int b = 0; b < mesh.block_count(); ++b) names.push_back(mesh.block_name(b));
  return patch_of(entry, key, text, names, D);
}

// u = 4 s (1 - s) peak, s the position along the side between its end points (2D).
template <int D>
BoundaryCondition<D> parabolic_inlet(const config::Section& b, const typename DualMesh<D>::Vector& peak,
                                     const std::pair<typename DualMesh<D>::Vector, typename DualMesh<D>::Vector>& ends) {
  using Vector = typename DualMesh<D>::Vector;
  if (D == 3) b.fail("profile", "a parabolic profile is for 2D grids (between a side's two ends); in 3D give u, v, w as functions (profile: function)");
  const Vector a = ends.first, d = ends.second - ends.first;
  return BoundaryCondition<D>::inlet([=](const Vector& x) -> Vector {
    const double s = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return 4 * s * (1 - s) * peak;
  });
}

// u, v (and w) as functions of x, y (z) and t from the entry's expressions (0 when not given).
template <int D>
BoundaryCondition<D> function_inlet(const config::Section& b) {
  using Vector = typename DualMesh<D>::Vector;
  if (!b.has("u")) b.fail("profile", D == 2 ? "a function inlet needs `u` (and `v`, 0 when left out) as functions of x, y, t"
                                            : "a function inlet needs `u` (and `v`, `w`, 0 when left out) as functions of x, y, z, t");
  if (D == 2 && b.has("w")) b.fail("w", "the grid is planar (2D): give u and v only");
  std::vector<FieldExpression> f;
  for (const char* key : {"u", "v", "w"}) f.emplace_back(b.has(key) ? b.get_text(key) : std::string("0"));
  return BoundaryCondition<D>::inlet_in_time([f](const Vector& x, double t) {
    Vector v;
    for (int c = 0; c < D; ++c) v[c] = D == 2 ? f[static_cast<std::size_t>(c)](x[0], x[1], t) : f[static_cast<std::size_t>(c)](x[0], x[1], x[D - 1], t);
    return v;
  });
}

template <int D>
bool has_faces(const DualMesh<D>& mesh, int patch) {
  for (const auto& e : mesh.boundary_faces())
    if (e.patch == patch) return true;
  return false;
}
}  // namespace

config::SectionSpec boundary_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("side", "the side of the grid: imin, imax, jmin, jmax (i = 0, i = ni-1, j = 0, j = nj-1); <block>.<side> on a grid of several blocks")
                .required()
                .rule(side_problem),
            choice("type", {"wall", "inlet", "outlet", "slip", "far_field", "periodic"}, "the boundary condition").required()};
  s.selector = "type";
  s.variants["wall"] = {"no-slip wall moving with `velocity` (a lid, a moving wall)",
                        {vector3("velocity", "wall velocity (U0); z ignored in 2D").with_default(Eigen::Vector3d(0, 0, 0))}};
  s.variants["inlet"] = {"velocity inlet",
                         {vector3("velocity", "inflow velocity (U0); the peak of a parabolic profile (uniform and parabolic profiles need it)"),
                          choice("profile", {"uniform", "parabolic", "function"},
                                 "uniform, parabolic between the side's end points (zero there, `velocity` midway), or `u` and `v` as functions")
                              .with_default(std::string("uniform")),
                          text("u", "profile function: u(x, y, t), e.g. '6 * y * (4.1 - y) / 4.1^2 * sin(_pi * t / 8)' (muparser: + - * / ^, sin cos exp sqrt ..., _pi)")
                              .rule(FieldExpression::problem),
                          text("v", "profile function: v(x, y, t) (default 0)").rule(FieldExpression::problem),
                          text("w", "profile function in 3D: w(x, y, z, t) (default 0); u and v take z there too").rule(FieldExpression::problem)}};
  s.variants["outlet"] = {"fixed pressure, zero-gradient velocity", {real("pressure", "outlet pressure").with_default(0.0)}};
  s.variants["slip"] = {"no flux and no shear: a symmetry plane or slip wall", {}};
  s.variants["far_field"] = {"free stream: its velocity where it enters, an outlet at `pressure` where it leaves",
                             {vector3("velocity", "free-stream velocity (U0)").required(), real("pressure", "free-stream pressure").with_default(0.0)}};
  s.variants["periodic"] = {"joined to its `partner` side moved by the period (the translation between the two sides): what leaves one enters the other",
                            {text("partner", "the other side: imin, ... or <block>.<side>; its points must be this side's moved by one translation")
                                 .required()
                                 .rule(side_problem)}};
  s.unique_in_list = {"side"};
  return s;
}

std::vector<PeriodicPair> periodic_pairs(const config::Section& c, const std::vector<std::string>& blocks, int dimension) {
  std::vector<PeriodicPair> pairs;
  if (!c.has("boundaries")) return pairs;
  std::vector<int> listed;  // patches already in a pair
  for (const config::Section& b : c.list("boundaries")) {
    if (b.get_text("type") != "periodic") continue;
    const int a = patch_of(b, "side", b.get_text("side"), blocks, dimension), p = patch_of(b, "partner", b.get_text("partner"), blocks, dimension);
    if (a == p) b.fail("partner", "a side cannot be periodic with itself; name the opposite side");
    const bool same = std::any_of(pairs.begin(), pairs.end(), [&](const PeriodicPair& q) { return q.patch_a == p && q.patch_b == a; });
    if (same) continue;  // the partner's own entry, naming this side back
    for (int patch : {a, p})
      if (std::find(listed.begin(), listed.end(), patch) != listed.end())
        b.fail("side", "'" + b.get_text(patch == a ? "side" : "partner") + "' is already periodic with another side");
    listed.push_back(a), listed.push_back(p);
    pairs.push_back({a, p});
  }
  return pairs;
}

config::SectionSpec solver_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {integer("correctors", "PISO pressure corrections per step, at least").at_least(1).at_most(20).with_default(2LL),
            integer("max_correctors", "... and at most, while a correction still changes the velocity by more than corrector_tolerance")
                .at_least(1).at_most(50).with_default(8LL),
            real("corrector_tolerance", "largest velocity change of a correction, relative to the largest velocity, that ends the corrections")
                .above(0).at_most(1).with_default(1e-3),
            real("corrector_pressure_tolerance",
                 "... and (when above 0) largest spread of a correction's pressure change, relative to the largest |v|^2, that ends them; "
                 "keeps the count from varying and two correctors from leaving a lasting force error (0: velocity only). Left out: "
                 "1e-2 in time-accurate runs, 0 in steady ones (steady_tolerance above 0)")
                .at_least(0).at_most(1),
            integer("outer_iterations", "momentum re-assemblies per step (nonlinear iterations)").at_least(1).at_most(50).with_default(1LL),
            integer("nonorthogonal_sweeps",
                    "momentum predictor solves per outer iteration on a non-orthogonal grid, each after the first with the non-orthogonal "
                    "diffusion of the one before (1: that diffusion from the last step's velocity, first order in time)")
                .at_least(1).at_most(10).with_default(2LL),
            boolean("nonorthogonal_in_correctors",
                    "the non-orthogonal diffusion re-evaluated before every PISO corrector from the latest velocity (false: from the "
                    "predictor's; large steps on skewed grids may then not settle)")
                .with_default(true),
            boolean("time_consistent_smoothing",
                    "the face fluxes' pressure smoothing (Rhie-Chow) keeps its values of the last two steps in the time derivative (Choi 1999): "
                    "a time-accurate run converges as the time step goes to zero (without it, not on skewed grids), and a steady state "
                    "hardly depends on the time step; on overset grids the old parts are kept only between field points")
                .with_default(true),
            boolean("near_wall_curvature",
                    "a boundary node's continuity takes the velocity's curvature along its inner faces' edges, which their averaged velocity "
                    "misses (its pressure second order instead of first)")
                .with_default(true),
            boolean("near_wall_closed",
                    "the near-wall curvature in a closed domain (no outlet) too, its sum spread over the domain: the wall pressure second "
                    "order instead of first, at one more pressure solve per step")
                .with_default(false),
            boolean("quadratic_face_fluxes",
                    "the continuity's face fluxes exact for quadratic velocity: the pressure second order in the max norm at the corners "
                    "of stretched or skewed 2D grids (h^2 |ln h| without; not yet at 3D grids' edges), at two more gradients per "
                    "velocity component and corrector. Left out: on, except on overset grids (not available there yet)"),
            choice("convection", {"upwind2", "upwind3", "upwind1"},
                   "convection scheme: second-order upwind, third-order upwind-biased (kappa = 1/3) or first-order upwind")
                .with_default(std::string("upwind2")),
            real("momentum_tolerance", "relative residual of the momentum solves").above(0).at_most(0.1).with_default(1e-8),
            real("pressure_tolerance", "relative residual of the pressure solves").above(0).at_most(0.1).with_default(1e-8),
            real("early_pressure_tolerance",
                 "... and (when above it) of those of the correctors before the `correctors`-th, never a step's last (OpenFOAM's relTol "
                 "on p before pFinal): at 1e-4 12 % less time a step on the 128^2 cavity, but MPI ranks then change the answer at ~1e-5 and "
                 "steady runs stall near |dv/dt| 3e-6 (0: off)")
                .at_least(0).at_most(0.1).with_default(0.0),
            real("local_time_step",
                 "steady runs: each node's pseudo-time step cut so that nu dt / h^2 is at most this there (h^2 from the node's viscous "
                 "coefficient), large steps on coarse cells and stable ones on fine or skewed cells; needs steady_tolerance (0: one step "
                 "everywhere)")
                .at_least(0)
                .with_default(0.0),
            real("steady_tolerance", "stop when max |dv/dt| falls below this (0: run to time.end)").at_least(0).with_default(0.0),
            integer("progress_every", "print a progress line every this many steps").at_least(1).with_default(50LL),
            integer("vtk_every", "write the fields as VTK every this many steps (0: at the end only)").at_least(0).with_default(0LL)};
  return s;
}

config::SectionSpec sample_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("name", "the sample's name: samples/<name>.csv").required(),
            text("block", "the block of the grid line (needed when the grid has several)"),
            integer("i", "2D: sample the grid line i = const (all j)").at_least(0),
            integer("j", "2D: sample the grid line j = const (all i)").at_least(0),
            vector3("from", "sample the straight line from this point (interpolated in the cells; z ignored in 2D)"),
            vector3("to", "... to this point"),
            integer("points", "points along the straight line, ends included").at_least(2).at_most(100000).with_default(101LL)};
  s.exactly_one_of = {{"i", "j", "from"}};
  s.unique_in_list = {"name"};
  return s;
}

namespace {
std::string sides_problem(const std::string& text) {
  std::stringstream in(text);
  std::string word;
  int n = 0;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    if (const std::string problem = side_problem(word); !problem.empty()) return problem;
    ++n;
  }
  return n == 0 ? "name at least one side" : "";
}
}  // namespace

config::SectionSpec forces_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("walls", "the sides whose force is integrated, e.g. 'jmin', 'imin,jmin' or 'ogrid.imin'").required().rule(sides_problem),
            real("reference_length", "L_ref of the coefficients: 2D C = F / (U0^2 L_ref / 2), C_m = M / (U0^2 L_ref^2 / 2)").above(0).with_default(1.0),
            real("reference_area", "3D: A_ref of C = F / (U0^2 A_ref / 2), C_m = M / (U0^2 A_ref L_ref / 2) (default L_ref^2)").above(0),
            vector3("moment_centre", "the point moments are taken about").with_default(Eigen::Vector3d(0, 0, 0))};
  return s;
}

config::SectionSpec probe_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {text("name", "the probe's name: columns <name>_u, <name>_v, <name>_p of probes.csv").required(),
            vector3("point", "where (z ignored in 2D); interpolated bilinearly (trilinearly in 3D) in the grid cell that holds it").required()};
  s.unique_in_list = {"name"};
  return s;
}

template <int D>
std::vector<bool> force_walls(const config::Section& forces, const DualMesh<D>& mesh) {
  std::vector<bool> walls(static_cast<std::size_t>(mesh.patch_count()), false);
  std::stringstream in(forces.get_text("walls"));
  std::string word;
  while (std::getline(in, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    const int patch = patch_of(forces, "walls", word, mesh);
    if (!has_faces(mesh, patch)) forces.fail("walls", "'" + word + "' is joined to another block (an interface or seam), not a wall");
    walls[static_cast<std::size_t>(patch)] = true;
  }
  return walls;
}

template <int D>
std::vector<BoundaryCondition<D>> boundary_conditions(const config::Section& c, const DualMesh<D>& mesh, const std::vector<bool>& overset) {
  using BC = BoundaryCondition<D>;
  std::vector<BC> patches(static_cast<std::size_t>(mesh.patch_count()));
  for (std::size_t p = 0; p < overset.size(); ++p)
    if (overset[p]) patches[p] = BC::overset();
  if (!c.has("boundaries")) return patches;
  for (const config::Section& b : c.list("boundaries")) {
    if (b.get_text("type") == "periodic") continue;  // joined when the mesh was built (periodic_pairs)
    const int patch = patch_of(b, "side", b.get_text("side"), mesh);
    if (!has_faces(mesh, patch))
      b.fail("side", "'" + b.get_text("side") + "' is joined to another block or to itself (an interface or O-grid seam): it takes no condition; remove the entry");
    if (static_cast<std::size_t>(patch) < overset.size() && overset[static_cast<std::size_t>(patch)])
      b.fail("side", "'" + b.get_text("side") + "' is an overset side of the assembly: the connectivity gives its values; remove the entry (or change the side's kind in the assembly file)");
    const std::string& type = b.get_text("type");
    BC& bc = patches[static_cast<std::size_t>(patch)];
    auto velocity = [&] { return typename BC::Vector(b.get_vector("velocity").head<D>()); };
    if (type == "outlet") bc = BC::outlet(b.get_real("pressure"));
    else if (type == "slip") bc = BC::slip();
    else if (type == "far_field") bc = BC::far_field(velocity(), b.get_real("pressure"));
    else if (type == "wall") bc = BC::wall(velocity());
    else if (b.get_text("profile") == "function") bc = function_inlet<D>(b);
    else if (!b.has("velocity")) b.fail("profile", "a " + b.get_text("profile") + " inlet needs `velocity`");
    else if (b.get_text("profile") == "uniform") bc = BC::inlet(velocity());
    else bc = parabolic_inlet<D>(b, velocity(), mesh.patch_ends(patch));
  }
  return patches;
}

template std::vector<bool> force_walls<2>(const config::Section&, const DualMesh<2>&);
template std::vector<bool> force_walls<3>(const config::Section&, const DualMesh<3>&);
template std::vector<BoundaryCondition<2>> boundary_conditions<2>(const config::Section&, const DualMesh<2>&, const std::vector<bool>&);
template std::vector<BoundaryCondition<3>> boundary_conditions<3>(const config::Section&, const DualMesh<3>&, const std::vector<bool>&);

FlowOptions flow_options(const config::Section& c) {
  const config::Section& flow = c.section("flow");
  if (!flow.has("reynolds")) flow.fail("reynolds", "the flow solver needs a Reynolds number (flow: {reynolds: ...})");
  const config::Section& s = c.section("solver");
  FlowOptions o;
  o.reynolds = flow.get_real("reynolds");
  o.time_step = c.section("time").get_real("step");
  o.correctors = static_cast<int>(s.get_int("correctors"));
  o.max_correctors = std::max(o.correctors, static_cast<int>(s.get_int("max_correctors")));
  o.corrector_tolerance = s.get_real("corrector_tolerance");
  o.corrector_pressure_tolerance = s.has("corrector_pressure_tolerance") ? s.get_real("corrector_pressure_tolerance")
                                   : s.get_real("steady_tolerance") > 0     ? 0.0
                                                                            : kTimeAccurateCorrectorPressureTolerance;
  o.outer_iterations = static_cast<int>(s.get_int("outer_iterations"));
  o.nonorthogonal_sweeps = static_cast<int>(s.get_int("nonorthogonal_sweeps"));
  o.nonorthogonal_in_correctors = s.get_bool("nonorthogonal_in_correctors");
  o.time_consistent_smoothing = s.get_bool("time_consistent_smoothing");
  o.near_wall_curvature = s.get_bool("near_wall_curvature");
  o.near_wall_closed = s.get_bool("near_wall_closed");
  if (s.has("quadratic_face_fluxes")) o.quadratic_face_fluxes = s.get_bool("quadratic_face_fluxes");
  const std::string scheme = s.get_text("convection");
  o.convection = scheme == "upwind1" ? Convection::Upwind1 : scheme == "upwind3" ? Convection::Upwind3 : Convection::Upwind2;
  o.local_viscous_number = s.get_real("local_time_step");
  if (o.local_viscous_number > 0 && !(s.get_real("steady_tolerance") > 0))
    s.fail("local_time_step", "local pseudo-time steps are for steady runs: set solver.steady_tolerance (e.g. 1e-6) as well, or remove "
                              "local_time_step for a time-accurate run");
  o.momentum_tolerance = s.get_real("momentum_tolerance");
  o.pressure_tolerance = s.get_real("pressure_tolerance");
  o.early_pressure_tolerance = s.get_real("early_pressure_tolerance");
  return o;
}

}  // namespace towtank
