#pragma once
// Where the solver gets its domain connectivity from: one interface, three backends (chosen in
// the case file or with --connectivity):
//   daemon     the suggar_like daemon over the FIFOs of a run directory (the paper's way; default)
//   inprocess  the connectivity library called directly (tests, small runs)
//   replay     DCI files recorded by an earlier run (--record), checked against step and iteration
// The same motions give the same DCI through all three. Any backend can also record what it gets.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocol/messages.hpp"
#include "shared/domain_connectivity.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::overset {

struct ConnectivityRequest {
  std::int64_t step = 0, iteration = 0;
  double time = 0;
  std::vector<protocol::ObjectPlacement> objects;        // local transforms, by object name
  const std::vector<std::vector<double>>* level_set = nullptr;  // conform the free surface when given
};

// The connectivity could not be had: the daemon died, timed out, refused, or a replay file is
// missing. The message names the step, the iteration and what to do.
class ConnectivityLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConnectivityBackend {
 public:
  virtual ~ConnectivityBackend() = default;
  connectivity::DomainConnectivity update(const ConnectivityRequest& request);
  virtual void shutdown() {}
  double wait_seconds() const { return wait_seconds_; }  // total time spent in update()
  // Of that, the time the connectivity itself took (the daemon's own figure in READY; all of it
  // for the in-process engine): the rest is signalling and transfer.
  virtual double assembly_seconds() const { return wait_seconds_; }
  std::size_t requests() const { return requests_; }
  // Per request: the wait less the connectivity's own time (signalling and transfer), seconds.
  const std::vector<double>& overheads() const { return overheads_; }

 protected:
  virtual connectivity::DomainConnectivity fetch(const ConnectivityRequest& request) = 0;

 private:
  double wait_seconds_ = 0;
  std::size_t requests_ = 0;
  std::vector<double> overheads_;
  std::string record_dir_;
  friend std::unique_ptr<ConnectivityBackend> make_backend(const struct BackendOptions&, connectivity::Assembly&);
};

struct BackendOptions {
  std::string kind = "daemon";  // daemon | inprocess | replay
  std::string run_dir;          // daemon: the run directory shared with suggar_like serve
  std::string carrier = "file"; // daemon: file | shm
  double timeout = 600;         // daemon: seconds to wait for a READY (and to connect)
  std::string replay_dir;       // replay: where the recorded DCI files are
  std::string record_dir;       // any: also write every DCI there (dci_s<step>_i<iteration>.h5)
};

std::unique_ptr<ConnectivityBackend> make_backend(const BackendOptions& options, connectivity::Assembly& assembly);
std::string recorded_dci_name(std::int64_t step, std::int64_t iteration);

}  // namespace towtank::overset
