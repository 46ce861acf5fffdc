#include "suggar_like/daemon.hpp"

#include <signal.h>

#include <chrono>
#include <thread>

#include "protocol/carrier.hpp"
#include "protocol/fifo_channel.hpp"
#include "protocol/messages.hpp"
#include "shared/error.hpp"
#include "shared/logging.hpp"
#include "suggar_like/assembly_digest.hpp"
#include "suggar_like/assembly_file.hpp"
#include "suggar_like/connectivity_engine.hpp"
#include "suggar_like/free_surface_conformation.hpp"

namespace towtank::connectivity {
namespace {

namespace pr = towtank::protocol;
volatile bool g_stop = false;
void on_signal(int) { g_stop = true; }

void send_error(pr::FifoChannel& ch, pr::ErrorCode code, const std::string& text) {
  try {
    ch.send(pr::MessageType::Error, pr::encode(pr::ErrorMessage{code, text}), 2);
  } catch (const pr::ProtocolError&) {
    // The solver may be gone already: nothing more to tell it.
  }
}

pr::Ready answer(ConnectivityEngine& engine, Assembly& a, pr::Carrier& carrier, const pr::Motion& m, std::uint64_t seq,
                 double debug_delay) {
  for (const pr::ObjectPlacement& p : m.objects) a.objects.set_local(p.object, p.local);
  if (debug_delay > 0) std::this_thread::sleep_for(std::chrono::duration<double>(debug_delay));
  DomainConnectivity d = engine.assemble(grid_transforms(a), m.step, m.iteration);
  if (m.conform_free_surface) conform_free_surface(a, d, carrier.get_level_set(m.level_set));
  const AssemblyStats& s = engine.last_stats();
  pr::Ready r;
  r.answered = seq;
  const auto t0 = std::chrono::steady_clock::now();
  r.dci = carrier.put_dci(d, seq);
  spdlog::debug("DCI put on the carrier in {:.4f} s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  r.receptors = s.receptors();
  r.orphans = s.orphans();
  for (const auto& g : s.grids) r.holes += g.holes;
  r.seconds = s.total_seconds;
  return r;
}

int loop(pr::FifoChannel& ch, ConnectivityEngine& engine, Assembly& a, pr::Carrier& carrier, const ServeOptions& o) {
  while (true) {
    const pr::Frame f = ch.receive(o.idle_timeout);
    if (f.type == pr::MessageType::Shutdown) {
      spdlog::info("SHUTDOWN (sequence {}): stopping", f.sequence);
      return 0;
    }
    if (f.type != pr::MessageType::Motion) {
      send_error(ch, pr::ErrorCode::BadMessage, std::string("the daemon expects MOTION or SHUTDOWN, not ") + pr::to_string(f.type));
      continue;
    }
    const pr::Motion m = pr::decode_motion(f);
    std::string unknown;
    for (const auto& p : m.objects)
      if (!a.objects.contains(p.object)) unknown = p.object;
    if (!unknown.empty()) {
      send_error(ch, pr::ErrorCode::UnknownObject, "MOTION names object '" + unknown + "', which " + a.source + " does not have");
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    pr::Ready r;
    try {
      r = answer(engine, a, carrier, m, f.sequence, o.debug_delay);
    } catch (const std::exception& e) {
      send_error(ch, pr::ErrorCode::AssemblyFailed, e.what());
      continue;
    }
    ch.send(pr::MessageType::Ready, pr::encode(r));
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    spdlog::info("MOTION {} (step {}, iteration {}): {} receptors, {} holes, {} orphans; assembly {:.4f} s, answered in {:.4f} s",
              f.sequence, m.step, m.iteration, r.receptors, r.holes, r.orphans, r.seconds, total);
  }
}

}  // namespace

int serve(const ServeOptions& o) {
  ::signal(SIGINT, on_signal);
  ::signal(SIGTERM, on_signal);
  Assembly a = load_assembly(o.assembly);
  const std::uint64_t digest = assembly_digest(a);
  pr::RunDirectory dir(o.run_dir, pr::Side::Daemon);
  spdlog::info("suggar_like serve: {} (digest {}), run directory {}", o.assembly, digest_text(digest), o.run_dir);
  std::unique_ptr<pr::Carrier> carrier;
  int status = 1;
  try {
    pr::FifoChannel ch(dir, pr::Side::Daemon, o.connect_timeout, &g_stop);
    try {
      const pr::Hello h = pr::decode_hello(ch.receive(o.connect_timeout));
      if (h.assembly_digest != digest) {
        const std::string why = "the solver loaded a different assembly (digest " + digest_text(h.assembly_digest) + ", the daemon's " +
                                digest_text(digest) + " for " + o.assembly + "): start both with the same assembly and grids";
        send_error(ch, pr::ErrorCode::DigestMismatch, why);
        throw pr::PeerGone(why);  // told already: leave without a second ERROR
      }
      carrier = pr::make_carrier(h.carrier, o.run_dir);
      // The search trees and body surfaces are built before the answer: HELLO means ready to serve.
      ConnectivityEngine engine(a);
      ch.send(pr::MessageType::Hello, pr::encode(pr::Hello{pr::kProtocolVersion, "daemon", digest, h.carrier}));
      spdlog::info("HELLO from the solver: carrier {}", h.carrier);
      status = loop(ch, engine, a, *carrier, o);
    } catch (const pr::PeerGone&) {
      throw;
    } catch (const pr::ProtocolError& e) {
      // Tell the solver why before going: a damaged stream cannot be trusted any further.
      send_error(ch, pr::ErrorCode::BadMessage, e.what());
      throw;
    }
  } catch (const pr::PeerGone& e) {
    spdlog::error("{}; cleaning up", g_stop ? std::string("stopped by a signal") : std::string(e.what()));
    status = g_stop ? 0 : 1;
  } catch (const pr::ProtocolError& e) {
    spdlog::error("protocol error: {}; cleaning up", e.what());
  }
  if (carrier) carrier->cleanup();
  pr::make_carrier("shm", o.run_dir)->cleanup();
  dir.remove_fifos();
  return status;
}

}  // namespace towtank::connectivity
