#include "protocol/fifo_channel.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

namespace towtank::protocol {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string side_name(Side s) { return s == Side::Solver ? "solver" : "daemon"; }
std::string peer_name(Side s) { return s == Side::Solver ? "connectivity daemon" : "solver"; }

fs::path lock_file(const fs::path& dir, Side s) { return dir / (side_name(s) + ".lock"); }

// Whether some process holds the lock of `side` in `dir` right now.
bool held(const fs::path& dir, Side side) {
  const fs::path f = lock_file(dir, side);
  if (!fs::exists(f)) return false;
  try {
    boost::interprocess::file_lock l(f.c_str());
    if (!l.try_lock()) return true;
    l.unlock();
    return false;
  } catch (const boost::interprocess::interprocess_exception&) {
    return false;
  }
}

void make_fifo(const fs::path& p) {
  if (::mkfifo(p.c_str(), 0600) == 0 || errno == EEXIST) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0 || !S_ISFIFO(st.st_mode))
      throw ProtocolError(p.string() + " exists and is not a FIFO: remove it or choose another run directory");
    return;
  }
  throw ProtocolError(p.string() + ": cannot create the FIFO: " + std::strerror(errno));
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}
double remaining(Clock::time_point deadline) { return std::chrono::duration<double>(deadline - Clock::now()).count(); }

}  // namespace

RunDirectory::RunDirectory(fs::path dir, Side side) : dir_(std::move(dir)), side_(side) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw ProtocolError(dir_.string() + ": cannot create the run directory: " + ec.message());
  fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::replace, ec);
  const fs::path lf = lock_file(dir_, side_);
  { std::ofstream touch(lf, std::ios::app); }
  lock_ = boost::interprocess::file_lock(lf.c_str());
  if (!lock_.try_lock())
    throw ProtocolError(dir_.string() + ": another " + side_name(side_) +
                        " is using this run directory (its lock is held); stop it or choose another --run-dir");
  const Side other = side_ == Side::Solver ? Side::Daemon : Side::Solver;
  // FIFOs that neither side's running process made are left from a crashed run.
  if (!held(dir_, other)) remove_fifos();
  make_fifo(to_conn());
  make_fifo(to_solver());
}

RunDirectory::~RunDirectory() {
  try {
    lock_.unlock();
  } catch (...) {
  }
}

void RunDirectory::remove_fifos() const {
  std::error_code ec;
  fs::remove(to_conn(), ec);
  fs::remove(to_solver(), ec);
}

FifoChannel::FifoChannel(const RunDirectory& dir, Side side, double connect_timeout, const volatile bool* stop)
    : peer_(peer_name(side)), stop_(stop) {
  ::signal(SIGPIPE, SIG_IGN);  // a vanished reader shows as EPIPE, not as a signal
  const fs::path in = side == Side::Solver ? dir.to_solver() : dir.to_conn();
  const fs::path out = side == Side::Solver ? dir.to_conn() : dir.to_solver();
  in_ = ::open(in.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (in_ < 0) throw ProtocolError(in.string() + ": cannot open: " + std::strerror(errno));
  const auto deadline = deadline_after(connect_timeout);
  while (true) {
    out_ = ::open(out.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (out_ >= 0) break;
    if (errno != ENXIO) throw ProtocolError(out.string() + ": cannot open: " + std::strerror(errno));
    if (stop_ && *stop_) throw PeerGone("stopped while waiting for the " + peer_);
    if (remaining(deadline) <= 0)
      throw Timeout("no " + peer_ + " opened " + out.string() + " within " + std::to_string(int(connect_timeout)) +
                    " s: is it running with the same --run-dir?");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

FifoChannel::~FifoChannel() {
  if (in_ >= 0) ::close(in_);
  if (out_ >= 0) ::close(out_);
}

void FifoChannel::send_raw(const std::vector<std::uint8_t>& bytes, double timeout) {
  const auto deadline = deadline_after(timeout);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(out_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += std::size_t(n);
      continue;
    }
    if (n < 0 && errno == EPIPE) throw PeerGone("the " + peer_ + " exited (its end of the FIFO is closed)");
    if (n < 0 && errno != EAGAIN && errno != EINTR) throw ProtocolError(std::string("writing to the FIFO: ") + std::strerror(errno));
    pollfd p{out_, POLLOUT, 0};
    const double left = remaining(deadline);
    if (left <= 0) throw Timeout("the " + peer_ + " did not read a message within " + std::to_string(int(timeout)) + " s");
    ::poll(&p, 1, int(std::min(left, 0.2) * 1000) + 1);
    if (p.revents & (POLLERR | POLLHUP)) throw PeerGone("the " + peer_ + " exited (its end of the FIFO is closed)");
  }
}

std::uint64_t FifoChannel::send(MessageType type, const std::vector<std::uint8_t>& payload, double timeout) {
  const std::uint64_t seq = sequence_++;
  send_raw(encode_frame(type, seq, payload), timeout);
  return seq;
}

void FifoChannel::read_exactly(std::uint8_t* buf, std::size_t n, double timeout) {
  const auto deadline = deadline_after(timeout);
  std::size_t done = 0;
  while (done < n) {
    if (stop_ && *stop_) throw PeerGone("stopped");
    const double left = remaining(deadline);
    if (left <= 0) {
      if (done > 0) throw ProtocolError("truncated frame: " + std::to_string(done) + " of " + std::to_string(n) + " bytes arrived");
      throw Timeout("no message from the " + peer_ + " within " + std::to_string(int(timeout)) + " s");
    }
    pollfd p{in_, POLLIN, 0};
    const int r = ::poll(&p, 1, int(std::min(left, 0.2) * 1000) + 1);
    if (r < 0 && errno != EINTR) throw ProtocolError(std::string("waiting on the FIFO: ") + std::strerror(errno));
    if (r <= 0) continue;
    if (p.revents & POLLIN) {
      const ssize_t got = ::read(in_, buf + done, n - done);
      if (got > 0) {
        done += std::size_t(got);
        continue;
      }
      if (got == 0 && done > 0)
        throw PeerGone("the " + peer_ + " exited in the middle of a frame (truncated: " + std::to_string(done) + " of " +
                       std::to_string(n) + " bytes)");
      if (got == 0) throw PeerGone("the " + peer_ + " exited (end of file on the FIFO)");
      if (errno != EAGAIN && errno != EINTR) throw ProtocolError(std::string("reading the FIFO: ") + std::strerror(errno));
    } else if (p.revents & (POLLHUP | POLLERR)) {
      throw PeerGone("the " + peer_ + " exited (its end of the FIFO is closed)");
    }
  }
}

Frame FifoChannel::receive(double timeout) {
  std::uint8_t header[kHeaderSize];
  read_exactly(header, kHeaderSize, timeout);
  const FrameHeader h = decode_header(header);
  std::vector<std::uint8_t> payload(h.length);
  // The rest of a frame follows its header at once: a short wait, then "truncated".
  read_exactly(payload.data(), payload.size(), std::min(timeout, 5.0));
  return check_payload(h, std::move(payload));
}

}  // namespace towtank::protocol
