#pragma once
// Little-endian encoding of the protocol's fields, whatever the host: ByteWriter appends,
// ByteReader reads with bounds checks and throws ProtocolError naming the field that ran out.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/rigid_transform.hpp"

namespace towtank::protocol {

class ProtocolError : public std::runtime_error {
 public:
  explicit ProtocolError(const std::string& what) : std::runtime_error(what) {}
};

class ByteWriter {
 public:
  void reserve(std::size_t n) { bytes_.reserve(n); }
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    put(u, 8);
  }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  void put(std::uint64_t v, int n) {
    for (int b = 0; b < n; ++b) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
  }
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, std::string what) : p_(data), n_(size), what_(std::move(what)) {}
  std::uint8_t u8(const char* field) { return static_cast<std::uint8_t>(get(1, field)); }
  std::uint16_t u16(const char* field) { return static_cast<std::uint16_t>(get(2, field)); }
  std::uint32_t u32(const char* field) { return static_cast<std::uint32_t>(get(4, field)); }
  std::uint64_t u64(const char* field) { return get(8, field); }
  std::int64_t i64(const char* field) { return static_cast<std::int64_t>(get(8, field)); }
  double f64(const char* field) {
    const std::uint64_t u = get(8, field);
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  std::string text(const char* field, std::size_t max_length) {
    const std::uint32_t len = u32(field);
    if (len > max_length || len > n_ - at_)
      throw ProtocolError(what_ + ": field '" + field + "' claims " + std::to_string(len) + " bytes, " +
                          std::to_string(n_ - at_) + " are left (at most " + std::to_string(max_length) + ")");
    std::string s(reinterpret_cast<const char*>(p_ + at_), len);
    at_ += len;
    return s;
  }
  // A count of items of `item_size` bytes each that must fit in what is left.
  std::uint32_t count(const char* field, std::size_t item_size) {
    const std::uint32_t c = u32(field);
    if (item_size > 0 && c > (n_ - at_) / item_size)
      throw ProtocolError(what_ + ": field '" + std::string(field) + "' claims " + std::to_string(c) + " items, only " +
                          std::to_string((n_ - at_) / item_size) + " fit in what is left");
    return c;
  }
  const std::uint8_t* raw(std::size_t n, const char* field) {
    if (n > n_ - at_) throw ProtocolError(what_ + ": field '" + std::string(field) + "' runs past the end");
    const std::uint8_t* r = p_ + at_;
    at_ += n;
    return r;
  }
  std::size_t left() const { return n_ - at_; }
  void expect_end() const {
    if (at_ != n_) throw ProtocolError(what_ + ": " + std::to_string(n_ - at_) + " bytes left over after the last field");
  }

 private:
  std::uint64_t get(int n, const char* field) {
    if (std::size_t(n) > n_ - at_)
      throw ProtocolError(what_ + ": truncated at field '" + std::string(field) + "' (" + std::to_string(n_ - at_) + " of " +
                          std::to_string(n) + " bytes)");
    std::uint64_t v = 0;
    for (int b = 0; b < n; ++b) v |= std::uint64_t(p_[at_ + std::size_t(b)]) << (8 * b);
    at_ += std::size_t(n);
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_, at_ = 0;
  std::string what_;
};

// A rigid transform on the wire: the rotation's 9 entries row by row, then the translation.
inline void put_transform(ByteWriter& w, const RigidTransform& t) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.f64(t.rotation(r, c));
  for (int r = 0; r < 3; ++r) w.f64(t.translation[r]);
}

// The same read back, refused (naming `what`) unless finite with a proper rotation.
inline RigidTransform get_transform(ByteReader& r, const std::string& what) {
  RigidTransform t;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) t.rotation(i, c) = r.f64("rotation");
  for (int i = 0; i < 3; ++i) t.translation[i] = r.f64("translation");
  if (!t.rotation.allFinite() || !t.translation.allFinite()) throw ProtocolError(what + ": a transform is not finite");
  if ((t.rotation * t.rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 || t.rotation.determinant() < 0)
    throw ProtocolError(what + ": a rotation matrix is not a proper rotation");
  return t;
}

}  // namespace towtank::protocol
