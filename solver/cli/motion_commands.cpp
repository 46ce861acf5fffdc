#include "solver/cli/motion_commands.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>

#include "shared/atomic_file.hpp"
#include "shared/error.hpp"
#include "shared/hdf5_checkpoint.hpp"
#include "solver/cli/plot.hpp"
#include "solver/cli/run_context.hpp"
#include "solver/motions/kinematics.hpp"
#include "solver/motions/motion_case.hpp"
#include "solver/propeller/propeller_case.hpp"
#include "solver/waves/wave_case.hpp"

namespace towtank {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

struct Args {
  std::string case_file, output, restart;
  int checkpoint_every = 0;
};

int steps_of(const config::Section& time) {
  return static_cast<int>(std::ceil(time.get_real("end") / time.get_real("step") - 1e-9));
}

void write_motion_row(std::ofstream& out, const motions::SixDofBody& b) {
  const motions::MotionState& s = b.state();
  const motions::Vector6d nu = b.ship_velocity();
  char line[512];
  std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", s.time,
                s.eta[0], s.eta[1], s.eta[2], s.eta[3] / kDegree, s.eta[4] / kDegree, s.eta[5] / kDegree, nu[0], nu[1], nu[2],
                nu[3] / kDegree, nu[4] / kDegree, nu[5] / kDegree);
  out << line;
}

struct MovingBody {
  motions::SixDofBody body;
  motions::BodyLoads loads;  // propeller reaction: constant in the ship frame
  std::ofstream csv;
  std::filesystem::path csv_file;
};

void write_checkpoint(const std::filesystem::path& file, std::int64_t step, double dt, const std::vector<MovingBody>& bodies) {
  CheckpointWriter w(file);
  w.write("run/step", std::vector<std::int64_t>{step});
  w.write("run/time_step", std::vector<double>{dt});
  for (const MovingBody& b : bodies) w.write("motions/" + b.body.name(), b.body.checkpoint());
  w.commit();
}

// Restores the bodies from a checkpoint; returns the step it was written at.
std::int64_t restart_from(const std::filesystem::path& file, double dt, std::vector<MovingBody>& bodies) {
  const CheckpointReader r(file);
  const std::vector<double> saved_dt = r.doubles("run/time_step");
  if (saved_dt.size() != 1 || saved_dt[0] != dt)
    throw InputError(file.string() + ": the checkpoint was written with time.step " + (saved_dt.empty() ? "?" : std::to_string(saved_dt[0])) +
                     ", the case has " + std::to_string(dt) + "; restart with the same step");
  for (MovingBody& b : bodies) {
    if (!r.has("motions/" + b.body.name()))
      throw InputError(file.string() + ": the checkpoint has no body '" + b.body.name() + "' (written by another case?)");
    b.body.restore(r.doubles("motions/" + b.body.name()));
  }
  const std::vector<std::int64_t> step = r.integers("run/step");
  if (step.size() != 1) throw InputError(file.string() + ": the checkpoint's run/step is damaged");
  return step[0];
}


int run_motions(const Args& a) {
  RunContext r = open_run(a.case_file, a.output);
  const config::Section& c = r.config;
  if (!c.has("bodies")) throw InputError(a.case_file + ": the case has no bodies: section; nothing to integrate");
  const double g = gravity_of(c, "the weight of the bodies");
  const config::Section& time = c.section("time");
  const double dt = time.get_real("step");
  const int steps = steps_of(time), every = static_cast<int>(time.get_int("output_every"));
  std::vector<MovingBody> bodies;
  for (const config::Section& e : c.list("bodies")) {
    motions::SixDofBody body = motions::make_body(e, g);
    motions::BodyLoads loads;
    if (e.has("propeller")) loads = propeller::make_propeller(e.section("propeller")).reaction_on_body(body.body().centre_of_rotation);
    bodies.push_back({std::move(body), loads, {}, r.output / "motions" / (e.get_text("name") + ".csv")});
  }
  std::int64_t first = 1;
  if (!a.restart.empty()) {
    first = restart_from(a.restart, dt, bodies) + 1;
    spdlog::info("restarted from {} at step {} (t = {})", a.restart, first - 1, bodies.front().body.state().time);
  }
  for (MovingBody& b : bodies) {
    std::filesystem::create_directories(b.csv_file.parent_path());
    // A restarted run appends to the history the interrupted run wrote.
    if (!a.restart.empty()) truncate_history(b.csv_file, b.body.state().time);
    b.csv.open(b.csv_file, a.restart.empty() ? std::ios::trunc : std::ios::app);
    if (!b.csv) throw InputError(b.csv_file.string() + ": cannot write the motion history");
    if (a.restart.empty()) {
      b.csv << "time,x,y,z,roll_deg,pitch_deg,yaw_deg,u,v,w,p_deg,q_deg,r_deg\n";
      write_motion_row(b.csv, b.body);
    }
  }
  const auto checkpoint = r.output / "checkpoint.h5";
  for (std::int64_t n = first; n <= steps; ++n) {
    {
      auto t = r.timers.scope("6DOF integration");
      for (MovingBody& b : bodies) motions::integrate(b.body, dt, 1, [&](const motions::MotionState&) { return b.loads; });
    }
    if (n % every == 0 || n == steps)
      for (MovingBody& b : bodies) write_motion_row(b.csv, b.body);
    if (a.checkpoint_every > 0 && (n % a.checkpoint_every == 0 || n == steps)) {
      auto t = r.timers.scope("checkpoint");
      for (MovingBody& b : bodies) b.csv.flush();
      write_checkpoint(checkpoint, n, dt, bodies);
    }
  }
  for (MovingBody& b : bodies) {
    b.csv.close();
    const motions::MotionState& s = b.body.state();
    spdlog::info("body {}: t = {}, {} ({}), eta = ({:.6g}, {:.6g}, {:.6g}) L, ({:.6g}, {:.6g}, {:.6g}) deg", b.body.name(), s.time,
                 steps, motions::to_string(b.body.integrator()), s.eta[0], s.eta[1], s.eta[2], s.eta[3] / kDegree,
                 s.eta[4] / kDegree, s.eta[5] / kDegree);
    const auto png = r.output / "motions" / (b.body.name() + ".png");
    if (plot_csv(b.csv_file, png, "body " + b.body.name(), "t (L/U0)", "displacement (L), angle (deg)",
                 {{2, "x"}, {3, "y"}, {4, "z"}, {5, "roll"}, {6, "pitch"}, {7, "yaw"}}))
      spdlog::info("wrote {} and {}", b.csv_file.string(), png.string());
    else
      spdlog::info("wrote {}", b.csv_file.string());
  }
  if (a.checkpoint_every > 0) spdlog::info("checkpoint: {} (continue with --restart)", checkpoint.string());
  spdlog::info("where the time went:\n{}", r.timers.table());
  return 0;
}

int run_waves(const Args& a) {
  RunContext r = open_run(a.case_file, a.output);
  const config::Section& c = r.config;
  const config::Section& w = c.section("waves");
  const double g = gravity_of(c, "the wave dispersion relation");
  const std::optional<waves::IncidentWaves> sea = waves::make_waves(w, 1.0 / std::sqrt(g));
  if (!sea) w.fail("kind", "waves: kind is none: there are no waves to record");
  if (!w.has("probes")) w.fail("kind", "give waves.probes: the points where the elevation is recorded");
  const auto& probes = w.list("probes");
  const config::Section& time = c.section("time");
  const double dt = time.get_real("step");
  const int steps = steps_of(time);
  const auto csv = r.output / "waves" / "elevation.csv";
  std::filesystem::create_directories(csv.parent_path());
  std::ofstream out(csv);
  if (!out) throw InputError(csv.string() + ": cannot write the wave record");
  out << "time";
  for (const auto& p : probes) out << "," << p.get_text("name");
  out << "\n";
  std::vector<double> sum(probes.size(), 0.0), sum2(probes.size(), 0.0);
  {
    auto t = r.timers.scope("wave record");
    char value[32];
    for (int n = 0; n <= steps; ++n) {
      const double time_n = n * dt;
      out << time_n;
      for (std::size_t p = 0; p < probes.size(); ++p) {
        const Eigen::Vector3d x = probes[p].get_vector("position");
        const double xi = sea->elevation(x.x(), x.y(), time_n);
        sum[p] += xi;
        sum2[p] += xi * xi;
        std::snprintf(value, sizeof value, ",%.10g", xi);
        out << value;
      }
      out << "\n";
    }
  }
  out.close();
  const double count = steps + 1.0;
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const double var = sum2[p] / count - (sum[p] / count) * (sum[p] / count);
    spdlog::info("probe {}: significant height of the record 4 sqrt(m0) = {:.5g} L ({} components)", probes[p].get_text("name"),
                 4 * std::sqrt(var), sea->components().size());
  }
  if (w.get_text("kind") == "irregular") spdlog::info("sea state: H_1/3 = {:.5g} L", w.get_real("significant_height"));
  std::vector<PlotSeries> series;
  for (std::size_t p = 0; p < probes.size(); ++p) series.push_back({static_cast<int>(p) + 2, probes[p].get_text("name")});
  const auto png = r.output / "waves" / "elevation.png";
  const bool plotted = plot_csv(csv, png, "incident wave elevation", "t (L/U0)", "elevation (L)", series);
  spdlog::info("wrote {}{}", csv.string(), plotted ? " and " + png.string() : "");
  spdlog::info("where the time went:\n{}", r.timers.table());
  return 0;
}

CLI::App* add_case_runner(CLI::App& app, std::function<int()>& run, const char* name, const char* doc,
                          int (*body)(const Args&), const std::shared_ptr<Args>& a) {
  CLI::App* cmd = app.add_subcommand(name, doc);
  cmd->add_option("case", a->case_file, "case file (YAML)")->required();
  cmd->add_option("--output", a->output, "output folder (default: the case's output.directory)");
  cmd->callback([a, body, &run] { run = [a, body] { return body(*a); }; });
  return cmd;
}

}  // namespace

void add_motion_commands(CLI::App& app, std::function<int()>& run) {
  auto m = std::make_shared<Args>();
  CLI::App* motions = add_case_runner(app, run, "motions", "integrate the case's bodies (gravity, springs, propellers; no flow) to CSV and PNG",
                                      run_motions, m);
  motions->add_option("--checkpoint-every", m->checkpoint_every, "write OUTPUT/checkpoint.h5 every N steps and at the end (0: never)")
      ->check(CLI::NonNegativeNumber);
  motions->add_option("--restart", m->restart, "continue from this checkpoint file (the same case and time step)");
  add_case_runner(app, run, "waves", "record the case's incident waves at its probes to CSV and PNG", run_waves, std::make_shared<Args>());
}

}  // namespace towtank
