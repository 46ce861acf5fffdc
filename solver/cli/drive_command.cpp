#include "solver/cli/drive_command.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

#include "protocol/dci_blob.hpp"
#include "protocol/fifo_channel.hpp"
#include "protocol/messages.hpp"
#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "solver/overset/connectivity_backend.hpp"
#include "suggar_like/assembly_digest.hpp"
#include "suggar_like/assembly_file.hpp"

namespace towtank {
namespace {

namespace pr = towtank::protocol;

struct DriveOptions {
  std::string assembly;
  overset::BackendOptions backend;
  int steps = 50;
  int iterations = 1;
  double dt = 0.05, period = 2.0, amplitude = 0.05, yaw_deg = 2.0;
  std::string checksums, fault;
  bool free_surface = false;
};

// A level set for free-surface conformation: an inclined plane through the moving objects'
// region, phi = 0.05 + 0.1 x - z (z the vertical: y in a planar assembly), water where phi > 0.
std::vector<std::vector<double>> level_set(const connectivity::Assembly& a, double t) {
  const std::vector<RigidTransform> tr = connectivity::grid_transforms(a);
  const int vertical = a.grids.front().block.is_planar() ? 1 : 2;
  std::vector<std::vector<double>> phi(a.grids.size());
  for (std::size_t g = 0; g < a.grids.size(); ++g) {
    const StructuredBlock& b = a.grids[g].block;
    phi[g].resize(b.point_count());
    for (std::size_t n = 0; n < b.point_count(); ++n) {
      const Eigen::Vector3d x = tr[g].apply(b.point(n));
      phi[g][n] = 0.05 + 0.1 * x[0] + 0.02 * std::sin(t) - x[vertical];
    }
  }
  return phi;
}

// The prescribed motion of object number n at time t, on top of its placement in the file.
RigidTransform motion_at(const connectivity::Assembly& a, const std::string& object, std::size_t n, double t, const DriveOptions& o,
                         bool planar) {
  const double w = 2 * M_PI / o.period, phase = 0.7 * double(n);
  const Eigen::Vector3d shift(o.amplitude * std::sin(w * t + phase), 0.5 * o.amplitude * std::sin(w * t + phase + 1),
                              planar ? 0.0 : 0.3 * o.amplitude * std::sin(w * t + phase + 2));
  const double yaw = o.yaw_deg * M_PI / 180 * std::sin(w * t + phase);
  return body_placement(shift, {0, 0, yaw}, a.reference_points.at(object));
}

int send_fault(const DriveOptions& o, const connectivity::Assembly& a) {
  pr::RunDirectory dir(o.backend.run_dir, pr::Side::Solver);
  pr::FifoChannel ch(dir, pr::Side::Solver, o.backend.timeout);
  const std::uint64_t digest = connectivity::assembly_digest(a);
  std::vector<std::uint8_t> bytes = pr::encode_frame(pr::MessageType::Hello, 1, pr::encode(pr::Hello{1, "solver", digest, "file"}));
  if (o.fault == "garbage") {
    bytes.assign(64, 0);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = std::uint8_t(i * 37 + 11);
  } else if (o.fault == "truncated") {
    bytes.resize(bytes.size() - 5);
  } else if (o.fault == "wrong-version") {
    bytes[4] = 99;
  } else if (o.fault == "wrong-digest") {
    bytes = pr::encode_frame(pr::MessageType::Hello, 1, pr::encode(pr::Hello{1, "solver", digest + 1, "file"}));
  } else if (o.fault == "huge-length") {
    bytes[16] = bytes[17] = bytes[18] = bytes[19] = 0xff;
  } else {
    throw InputError("unknown --fault '" + o.fault + "' (garbage, truncated, wrong-version, wrong-digest, huge-length)");
  }
  ch.send_raw(bytes);
  try {
    const pr::Frame f = ch.receive(o.backend.timeout);
    if (f.type == pr::MessageType::Error) spdlog::error("the daemon refused: {}", pr::decode_error(f).text);
  } catch (const pr::ProtocolError& e) {
    spdlog::error("after the bad frame: {}", e.what());
  }
  dir.remove_fifos();
  return 1;
}

int drive(DriveOptions o) {
  connectivity::Assembly a = connectivity::load_assembly(o.assembly);
  if (!o.fault.empty()) return send_fault(o, a);
  const bool planar = a.grids.front().block.is_planar();
  std::map<std::string, RigidTransform> placed;
  for (const auto& name : a.objects.names()) placed[name] = a.objects.local(name);
  std::unique_ptr<overset::ConnectivityBackend> backend;
  try {
    backend = overset::make_backend(o.backend, a);
  } catch (const overset::ConnectivityLost& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  std::ofstream sums;
  if (!o.checksums.empty()) {
    sums.open(o.checksums);
    sums << "step,iteration,dci_crc32,receptors,holes,orphans,conformed\n";
  }
  int status = 0;
  try {
    for (int step = 1; step <= o.steps; ++step)
      for (int it = 0; it < o.iterations; ++it) {
        overset::ConnectivityRequest r;
        r.step = step;
        r.iteration = it;
        // A nonlinear iteration moves the objects a little within the step, as a predicted motion would.
        r.time = (step + 0.1 * it) * o.dt;
        std::size_t n = 0;
        for (const auto& name : a.objects.names()) r.objects.push_back({name, motion_at(a, name, n++, r.time, o, planar) * placed[name]});
        std::vector<std::vector<double>> phi;
        if (o.free_surface) {
          for (const auto& p : r.objects) a.objects.set_local(p.object, p.local);
          phi = level_set(a, r.time);
          r.level_set = &phi;
        }
        const connectivity::DomainConnectivity d = backend->update(r);
        const auto blob = pr::dci_to_blob(d);
        std::size_t holes = 0;
        for (const auto& g : d.iblank)
          for (int v : g) holes += v == connectivity::kHole;
        std::size_t conformed = 0;
        if (d.pressure)
          for (auto c : d.pressure->conformed) conformed += c;
        if (sums)
          sums << step << "," << it << "," << pr::crc32(blob.data(), blob.size()) << "," << d.receptors.size() << "," << holes << ","
               << d.orphans.size() << "," << conformed << "\n";
        if (!d.orphans.empty()) spdlog::warn("step {}, iteration {}: {} orphans", step, it, d.orphans.size());
      }
  } catch (const overset::ConnectivityLost& e) {
    spdlog::error("{}", e.what());
    status = 1;
  }
  if (status == 0) backend->shutdown();
  const double n = std::max<double>(1, double(backend->requests()));
  const double overhead = backend->wait_seconds() - backend->assembly_seconds();
  std::vector<double> each = backend->overheads();
  std::sort(each.begin(), each.end());
  const double median = each.empty() ? 0.0 : each[each.size() / 2];
  spdlog::info("drive: {} connectivity requests through the {} backend, {:.3f} s waiting for connectivity ({:.3f} ms each), "
               "of which signalling and transfer {:.3f} ms each ({:.2f} % of the assembly time; median {:.3f} ms, {:.2f} %)",
               backend->requests(), o.backend.kind, backend->wait_seconds(), 1e3 * backend->wait_seconds() / n, 1e3 * overhead / n,
               backend->assembly_seconds() > 0 ? 100 * overhead / backend->assembly_seconds() : 0.0, 1e3 * median,
               backend->assembly_seconds() > 0 ? 100 * median * n / backend->assembly_seconds() : 0.0);
  return status;
}

}  // namespace

void add_drive_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<DriveOptions>();
  CLI::App* cmd = app.add_subcommand("drive", "play a prescribed motion of an assembly's objects through a connectivity backend");
  cmd->add_option("assembly", o->assembly, "the assembly file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--connectivity", o->backend.kind, "daemon, inprocess or replay")->capture_default_str();
  cmd->add_option("--run-dir", o->backend.run_dir, "daemon: the run directory suggar_like serve uses");
  cmd->add_option("--carrier", o->backend.carrier, "daemon: file or shm")->capture_default_str();
  cmd->add_option("--timeout", o->backend.timeout, "daemon: seconds to wait for the daemon")->capture_default_str();
  cmd->add_option("--record", o->backend.record_dir, "write every DCI into this folder (for replay)");
  cmd->add_option("--replay", o->backend.replay_dir, "replay: the folder of recorded DCI files");
  cmd->add_option("--steps", o->steps, "time steps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--iterations", o->iterations, "nonlinear iterations per step (a request each)")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--dt", o->dt, "time step")->capture_default_str();
  cmd->add_option("--period", o->period, "period of the motion")->capture_default_str();
  cmd->add_option("--amplitude", o->amplitude, "amplitude of the displacement")->capture_default_str();
  cmd->add_option("--yaw-deg", o->yaw_deg, "amplitude of the yaw")->capture_default_str();
  cmd->add_option("--checksums", o->checksums, "CSV: per request the CRC-32 of the DCI and its counts");
  cmd->add_flag("--free-surface", o->free_surface, "send a level set (an inclined plane) with every request: free-surface conformation");
  cmd->add_option("--fault", o->fault, "send a bad first frame: garbage, truncated, wrong-version, wrong-digest, huge-length");
  cmd->callback([o, &run] {
    run = [o] {
      if (!o->backend.record_dir.empty()) std::filesystem::create_directories(o->backend.record_dir);
      return drive(*o);
    };
  });
}

}  // namespace towtank
