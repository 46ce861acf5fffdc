#include "protocol/carrier.hpp"

#include <boost/interprocess/mapped_region.hpp>
#include <boost/interprocess/shared_memory_object.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "protocol/dci_blob.hpp"
#include "protocol/frame.hpp"
#include "protocol/wire.hpp"
#include "shared/error.hpp"
#include "shared/hdf5_checkpoint.hpp"

namespace towtank::protocol {
namespace {

namespace bip = boost::interprocess;
namespace fs = std::filesystem;

std::string strip(const std::string& location, const std::string& prefix) {
  if (location.rfind(prefix, 0) != 0)
    throw ProtocolError("carrier location '" + location + "' is not a '" + prefix + "' location: both sides must use the same carrier");
  return location.substr(prefix.size());
}

class FileCarrier : public Carrier {
 public:
  explicit FileCarrier(fs::path dir) : dir_(std::move(dir)) {}
  std::string put_dci(const connectivity::DomainConnectivity& d, std::uint64_t seq) override {
    const fs::path f = dir_ / ("dci_" + std::to_string(seq % 2) + ".h5");
    connectivity::write_dci(f, d);
    return "file:" + f.string();
  }
  connectivity::DomainConnectivity get_dci(const std::string& location) override {
    try {
      return connectivity::read_dci(strip(location, "file:"));
    } catch (const InputError& e) {
      throw ProtocolError(e.what());
    }
  }
  std::string put_level_set(const std::vector<std::vector<double>>& phi, std::uint64_t seq) override {
    const fs::path f = dir_ / ("level_set_" + std::to_string(seq % 2) + ".h5");
    CheckpointWriter w(f);
    for (std::size_t g = 0; g < phi.size(); ++g) w.write("grid_" + std::to_string(g), phi[g]);
    w.write("grids", std::vector<std::int64_t>{std::int64_t(phi.size())});
    w.commit();
    return "file:" + f.string();
  }
  std::vector<std::vector<double>> get_level_set(const std::string& location) override {
    try {
      CheckpointReader r(strip(location, "file:"));
      std::vector<std::vector<double>> phi(std::size_t(r.integers("grids").at(0)));
      for (std::size_t g = 0; g < phi.size(); ++g) phi[g] = r.doubles("grid_" + std::to_string(g));
      return phi;
    } catch (const InputError& e) {
      throw ProtocolError(e.what());
    }
  }
  void cleanup() override {
    std::error_code ec;
    for (const char* stem : {"dci_", "level_set_"})
      for (int b = 0; b < 2; ++b) fs::remove(dir_ / (stem + std::to_string(b) + ".h5"), ec);
  }

 private:
  fs::path dir_;
};

// Segments stay mapped between messages on both sides (and grow when a DCI outgrows them), so
// that a transfer is a copy into memory already resident, without page faults.
class ShmCarrier : public Carrier {
 public:
  explicit ShmCarrier(const std::string& run_dir) {
    // Segment names are global: derive them from the run directory's absolute path.
    const std::string abs = fs::absolute(run_dir).lexically_normal().string();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%08x", crc32(reinterpret_cast<const std::uint8_t*>(abs.data()), abs.size()));
    prefix_ = std::string("towtank_") + hex;
  }
  std::string put_dci(const connectivity::DomainConnectivity& d, std::uint64_t seq) override {
    return put(prefix_ + "_dci_" + std::to_string(seq % 2), dci_to_blob(d));
  }
  connectivity::DomainConnectivity get_dci(const std::string& location) override {
    const auto [data, size] = map(location);
    return dci_from_blob(data, size);
  }
  std::string put_level_set(const std::vector<std::vector<double>>& phi, std::uint64_t seq) override {
    return put(prefix_ + "_phi_" + std::to_string(seq % 2), level_set_to_blob(phi));
  }
  std::vector<std::vector<double>> get_level_set(const std::string& location) override {
    const auto [data, size] = map(location);
    return level_set_from_blob(data, size);
  }
  void cleanup() override {
    written_.clear();
    read_.clear();
    for (const char* what : {"_dci_", "_phi_"})
      for (int b = 0; b < 2; ++b) bip::shared_memory_object::remove((prefix_ + what + std::to_string(b)).c_str());
  }

 private:
  struct Segment {
    bip::mapped_region region;
    std::size_t capacity = 0;
  };

  std::string put(const std::string& name, const std::vector<std::uint8_t>& blob) {
    try {
      Segment& s = written_[name];
      if (s.capacity < blob.size()) {
        const std::size_t capacity = blob.size() + blob.size() / 4 + 4096;
        bip::shared_memory_object shm(bip::open_or_create, name.c_str(), bip::read_write);
        shm.truncate(bip::offset_t(capacity));
        s.region = bip::mapped_region(shm, bip::read_write, 0, capacity);
        s.capacity = capacity;
      }
      std::memcpy(s.region.get_address(), blob.data(), blob.size());
    } catch (const bip::interprocess_exception& e) {
      written_.erase(name);
      throw ProtocolError("shared memory '" + name + "' (" + std::to_string(blob.size()) + " bytes): " + e.what() +
                          " (is /dev/shm full?)");
    }
    return "shm:" + name + ":" + std::to_string(blob.size());
  }

  std::pair<const std::uint8_t*, std::size_t> map(const std::string& location) {
    const std::string rest = strip(location, "shm:");
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string::npos) throw ProtocolError("bad shared-memory location '" + location + "'");
    const std::string name = rest.substr(0, colon);
    std::size_t size = 0;
    try {
      size = std::stoull(rest.substr(colon + 1));
    } catch (...) {
      throw ProtocolError("bad shared-memory location '" + location + "'");
    }
    Segment& s = read_[name];
    if (s.capacity < size) {
      try {
        bip::shared_memory_object shm(bip::open_only, name.c_str(), bip::read_only);
        bip::offset_t actual = 0;
        if (!shm.get_size(actual) || std::size_t(actual) < size) {
          read_.erase(name);
          throw ProtocolError("shared memory '" + name + "' is smaller than the READY message says");
        }
        s.region = bip::mapped_region(shm, bip::read_only, 0, std::size_t(actual));
        s.capacity = std::size_t(actual);
      } catch (const bip::interprocess_exception& e) {
        read_.erase(name);
        throw ProtocolError("shared memory '" + name + "': " + e.what());
      }
    }
    return {static_cast<const std::uint8_t*>(s.region.get_address()), size};
  }

  std::string prefix_;
  std::map<std::string, Segment> written_, read_;
};

}  // namespace

std::unique_ptr<Carrier> make_carrier(const std::string& kind, const std::string& run_dir) {
  if (kind == "file") return std::make_unique<FileCarrier>(run_dir);
  if (kind == "shm") return std::make_unique<ShmCarrier>(run_dir);
  throw ProtocolError("unknown DCI carrier '" + kind + "' (file or shm)");
}

}  // namespace towtank::protocol
