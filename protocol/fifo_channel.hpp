#pragma once
// The two named pipes between towtank and suggar_like, in a private run directory:
//   DIR/            mode 0700
//   DIR/to_conn     FIFO 0600, solver -> daemon (MOTION, SHUTDOWN)
//   DIR/to_solver   FIFO 0600, daemon -> solver (READY, ERROR)
//   DIR/solver.lock, DIR/daemon.lock   one process per side (Boost.Interprocess file_lock)
// Whoever starts first creates the FIFOs. FIFOs found while neither side holds its lock are left
// from a crashed run and are replaced. A second process of the same side is refused.
//
// Each side opens its reading end first (non-blocking), then its writing end, which succeeds once
// the peer has opened its reading end (retried until the connect timeout). Reads and writes wait
// with poll() and a timeout; a peer that closed its end (EOF, POLLHUP, EPIPE) raises PeerGone.
#include <boost/interprocess/sync/file_lock.hpp>

#include <filesystem>
#include <memory>

#include "protocol/frame.hpp"

namespace towtank::protocol {

enum class Side { Solver, Daemon };

class PeerGone : public ProtocolError {
 public:
  using ProtocolError::ProtocolError;
};
class Timeout : public ProtocolError {
 public:
  using ProtocolError::ProtocolError;
};

// The run directory and this side's lock, held for the object's lifetime.
class RunDirectory {
 public:
  RunDirectory(std::filesystem::path dir, Side side);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path to_conn() const { return dir_ / "to_conn"; }
  std::filesystem::path to_solver() const { return dir_ / "to_solver"; }
  void remove_fifos() const;

 private:
  std::filesystem::path dir_;
  Side side_;
  boost::interprocess::file_lock lock_;
};

class FifoChannel {
 public:
  // Opens both FIFOs of `dir` for `side`; Timeout when the peer does not open its end in time.
  // `stop`, when given, is polled while waiting: a raised flag aborts with PeerGone("stopped").
  FifoChannel(const RunDirectory& dir, Side side, double connect_timeout_seconds, const volatile bool* stop = nullptr);
  ~FifoChannel();
  FifoChannel(const FifoChannel&) = delete;
  FifoChannel& operator=(const FifoChannel&) = delete;

  std::uint64_t send(MessageType type, const std::vector<std::uint8_t>& payload, double timeout_seconds = 10);
  void send_raw(const std::vector<std::uint8_t>& bytes, double timeout_seconds = 10);  // for fault tests
  Frame receive(double timeout_seconds);
  std::uint64_t next_sequence() const { return sequence_; }

 private:
  void read_exactly(std::uint8_t* out, std::size_t n, double timeout_seconds);
  int in_ = -1, out_ = -1;
  std::string peer_;
  std::uint64_t sequence_ = 1;
  const volatile bool* stop_;
};

}  // namespace towtank::protocol
