#include "solver/overset/connectivity_backend.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "protocol/carrier.hpp"
#include "protocol/fifo_channel.hpp"
#include "shared/error.hpp"
#include "suggar_like/assembly_digest.hpp"
#include "suggar_like/connectivity_engine.hpp"
#include "suggar_like/free_surface_conformation.hpp"

namespace towtank::overset {
namespace {

namespace pr = towtank::protocol;
using connectivity::DomainConnectivity;

std::string at(const ConnectivityRequest& r) {
  return "step " + std::to_string(r.step) + ", iteration " + std::to_string(r.iteration);
}

class InProcessBackend : public ConnectivityBackend {
 public:
  explicit InProcessBackend(connectivity::Assembly& a) : assembly_(a), engine_(a) {}

 protected:
  DomainConnectivity fetch(const ConnectivityRequest& r) override {
    for (const auto& p : r.objects) {
      if (!assembly_.objects.contains(p.object))
        throw ConnectivityLost(at(r) + ": no object '" + p.object + "' in " + assembly_.source);
      assembly_.objects.set_local(p.object, p.local);
    }
    DomainConnectivity d = engine_.assemble(connectivity::grid_transforms(assembly_), r.step, r.iteration);
    if (r.level_set) connectivity::conform_free_surface(assembly_, d, *r.level_set);
    return d;
  }

 private:
  connectivity::Assembly& assembly_;
  connectivity::ConnectivityEngine engine_;
};

class DaemonBackend : public ConnectivityBackend {
 public:
  DaemonBackend(const BackendOptions& o, const connectivity::Assembly& a)
      : options_(o), dir_(o.run_dir, pr::Side::Solver), carrier_(pr::make_carrier(o.carrier, o.run_dir)) {
    try {
      channel_ = std::make_unique<pr::FifoChannel>(dir_, pr::Side::Solver, o.timeout);
      channel_->send(pr::MessageType::Hello, pr::encode(pr::Hello{pr::kProtocolVersion, "solver", connectivity::assembly_digest(a), o.carrier}));
      const pr::Frame f = channel_->receive(o.timeout);
      if (f.type == pr::MessageType::Error) throw ConnectivityLost("the connectivity daemon refused: " + pr::decode_error(f).text);
      pr::decode_hello(f);
    } catch (const pr::ProtocolError& e) {
      throw ConnectivityLost(std::string("connecting to the connectivity daemon in ") + o.run_dir + ": " + e.what());
    }
  }
  ~DaemonBackend() override {
    carrier_->cleanup();
    dir_.remove_fifos();
  }
  void shutdown() override {
    try {
      channel_->send(pr::MessageType::Shutdown, {}, 5);
    } catch (const pr::ProtocolError&) {
    }
  }

 protected:
  DomainConnectivity fetch(const ConnectivityRequest& r) override {
    try {
      pr::Motion m{r.step, r.iteration, r.time, r.objects, r.level_set != nullptr, ""};
      const std::uint64_t seq = channel_->next_sequence();
      if (r.level_set) m.level_set = carrier_->put_level_set(*r.level_set, seq);
      channel_->send(pr::MessageType::Motion, pr::encode(m));
      const pr::Frame f = channel_->receive(options_.timeout);
      if (f.type == pr::MessageType::Error) throw ConnectivityLost(at(r) + ": the connectivity daemon answered: " + pr::decode_error(f).text);
      const pr::Ready ready = pr::decode_ready(f);
      if (ready.answered != seq)
        throw ConnectivityLost(at(r) + ": READY answers request " + std::to_string(ready.answered) + ", not " + std::to_string(seq));
      assembly_seconds_ += ready.seconds;
      const auto t0 = std::chrono::steady_clock::now();
      DomainConnectivity d = carrier_->get_dci(ready.dci);
      spdlog::debug("{}: DCI read from the carrier in {:.4f} s", at(r), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      return d;
    } catch (const pr::PeerGone& e) {
      throw ConnectivityLost("connectivity daemon exited at " + at(r) + " (" + e.what() + "); its log is beside " +
                             options_.run_dir + ": see why it stopped, then restart from the last checkpoint");
    } catch (const pr::ProtocolError& e) {
      throw ConnectivityLost("connectivity at " + at(r) + ": " + e.what());
    }
  }

 private:
  double assembly_seconds() const override { return assembly_seconds_; }

 private:
  double assembly_seconds_ = 0;
  BackendOptions options_;
  pr::RunDirectory dir_;
  std::unique_ptr<pr::Carrier> carrier_;
  std::unique_ptr<pr::FifoChannel> channel_;
};

class ReplayBackend : public ConnectivityBackend {
 public:
  explicit ReplayBackend(std::string dir) : dir_(std::move(dir)) {}

 protected:
  DomainConnectivity fetch(const ConnectivityRequest& r) override {
    const std::filesystem::path f = std::filesystem::path(dir_) / recorded_dci_name(r.step, r.iteration);
    DomainConnectivity d;
    try {
      d = connectivity::read_dci(f);
    } catch (const InputError& e) {
      throw ConnectivityLost("replay at " + at(r) + ": " + e.what() + " (was the run recorded with --record " + dir_ + "?)");
    }
    if (d.step != r.step || d.iteration != r.iteration)
      throw ConnectivityLost("replay at " + at(r) + ": " + f.string() + " was recorded for step " + std::to_string(d.step) +
                             ", iteration " + std::to_string(d.iteration));
    return d;
  }

 private:
  std::string dir_;
};

}  // namespace

std::string recorded_dci_name(std::int64_t step, std::int64_t iteration) {
  return "dci_s" + std::to_string(step) + "_i" + std::to_string(iteration) + ".h5";
}

DomainConnectivity ConnectivityBackend::update(const ConnectivityRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  const double assembled_before = assembly_seconds();
  DomainConnectivity d = fetch(request);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  wait_seconds_ += waited;
  overheads_.push_back(waited - (assembly_seconds() - assembled_before));
  ++requests_;
  if (!record_dir_.empty()) connectivity::write_dci(std::filesystem::path(record_dir_) / recorded_dci_name(request.step, request.iteration), d);
  return d;
}

std::unique_ptr<ConnectivityBackend> make_backend(const BackendOptions& o, connectivity::Assembly& assembly) {
  std::unique_ptr<ConnectivityBackend> b;
  if (o.kind == "inprocess") {
    b = std::make_unique<InProcessBackend>(assembly);
  } else if (o.kind == "daemon") {
    if (o.run_dir.empty()) throw InputError("the daemon backend needs a run directory (--run-dir)");
    b = std::make_unique<DaemonBackend>(o, assembly);
  } else if (o.kind == "replay") {
    if (o.replay_dir.empty()) throw InputError("the replay backend needs the recorded DCI folder (--replay DIR)");
    b = std::make_unique<ReplayBackend>(o.replay_dir);
  } else {
    throw InputError("unknown connectivity backend '" + o.kind + "' (daemon, inprocess or replay)");
  }
  b->record_dir_ = o.record_dir;
  return b;
}

}  // namespace towtank::overset
