#pragma once
// How the DCI (daemon -> solver) and the level set (solver -> daemon) travel; the FIFO message
// only says where. Two carriers, chosen by the solver's HELLO:
//   file: HDF5 files in the run directory (docs/dci-format.md; inspectable with suggar_like
//         inspect), "file:<path>"; two names used in turn.
//   shm:  Boost.Interprocess shared-memory segments, "shm:<name>:<bytes>", double-buffered: the
//         one written for sequence s is <prefix>_dci_<s % 2>, so the solver can still read the
//         previous one while the next is written.
// Segments are removed by cleanup() (both sides call it when they stop).
#include <memory>
#include <string>
#include <vector>

#include "shared/domain_connectivity.hpp"

namespace towtank::protocol {

class Carrier {
 public:
  virtual ~Carrier() = default;
  virtual std::string put_dci(const connectivity::DomainConnectivity& d, std::uint64_t sequence) = 0;
  virtual connectivity::DomainConnectivity get_dci(const std::string& location) = 0;
  virtual std::string put_level_set(const std::vector<std::vector<double>>& phi, std::uint64_t sequence) = 0;
  virtual std::vector<std::vector<double>> get_level_set(const std::string& location) = 0;
  virtual void cleanup() = 0;
};

// `kind` "file" or "shm"; `run_dir` names the files or (hashed) the segments.
std::unique_ptr<Carrier> make_carrier(const std::string& kind, const std::string& run_dir);

}  // namespace towtank::protocol
