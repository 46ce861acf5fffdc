#include "solver/case_schema.hpp"

#include "shared/grid_source.hpp"
#include "solver/flow/flow_case.hpp"
#include "solver/motions/motion_case.hpp"
#include "solver/overset/overset_case.hpp"
#include "solver/propeller/propeller_case.hpp"
#include "solver/waves/wave_case.hpp"

namespace towtank {

const config::SectionSpec& case_schema() {
  using namespace config;
  static const SectionSpec spec = [] {
    SectionSpec s;
    SectionSpec about;
    about.keys = {text("name", "the case's name, used in output file names").required(),
                  text("description", "one line on what the case shows").with_default(std::string(""))};
    SectionSpec output;
    output.keys = {
        path("directory", "where results go, relative to the case file").with_default(std::string("output")),
        choice("vtk_encoding", {"appended", "base64"}, "VTK binary layout: raw appended data or base64 inline")
            .with_default(std::string("appended")),
        text("plot3d_format", "format words for the Plot3D grids written to the output folder")
            .with_default(std::string("fortran,little,marker4,double,multi,3d"))
            .rule(plot3d_hint_problem),
    };
    SectionSpec log;
    log.keys = {choice("level", {"trace", "debug", "info", "warn", "error"}, "console and log-file level")
                    .with_default(std::string("info"))};
    SectionSpec flow;
    flow.keys = {real("reynolds", "Reynolds number U0 L / nu").above(0),
                 real("froude", "Froude number U0 / sqrt(g L); gravity is 1/Fr^2 in the project's units").above(0),
                 vector3("initial_velocity", "the velocity everywhere at t = 0 (a free stream: an impulsive start; a small cross-flow part seeds vortex shedding); boundary conditions apply on top")
                     .with_default(Eigen::Vector3d(0, 0, 0)),
                 vector3("body_force", "a uniform force per unit mass (S of Eq. 1, U0^2/L): the mean pressure gradient that drives a periodic channel")
                     .with_default(Eigen::Vector3d(0, 0, 0))};
    SectionSpec time;
    time.keys = {real("step", "time step (L/U0)").above(0).with_default(0.01),
                 real("end", "end time (L/U0)").above(0).with_default(10.0),
                 integer("output_every", "write results every this many steps").at_least(1).with_default(1LL)};
    SectionSpec body = motions::body_spec();
    body.keys.push_back(section("propeller", propeller::propeller_spec(), "a propeller disk moving with the body (Eqs. 28-33)"));
    s.keys = {
        section("case", about, "what the case is").required(),
        section_list("grids", grid_source_spec(), "the grids of the case, read from Plot3D files or generated").items(1),
        section("overset", overset::overset_spec(), "run on the overlapping grids of an assembly file instead of `grids:` (docs/flow-solver.md, Overset grids)"),
        section("flow", flow, "flow conditions"),
        section("time", time, "time stepping"),
        section_list("bodies", body, "bodies that move: mass properties and degrees of freedom (Eqs. 34-45)").items(1),
        section("waves", waves::waves_spec(), "incident waves (Eqs. 46-51)"),
        section_list("boundaries", boundary_spec(), "flow boundary conditions on the grid's sides; sides not listed are no-slip walls"),
        section("solver", solver_spec(), "flow solver settings (PISO, linear solvers, stopping)"),
        section_list("samples", sample_spec(), "line samples along grid lines or straight lines, written as CSV at the end"),
        section("forces", forces_spec(), "wall force and moment per step (Eqs. 40-41): forces.csv"),
        section_list("probes", probe_spec(), "point probes of u, v, p per step: probes.csv"),
        section("output", output, "what is written and where"),
        section("log", log, "logging"),
    };
    return s;
  }();
  return spec;
}

}  // namespace towtank
