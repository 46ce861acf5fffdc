#pragma once
// Helpers shared by the unit tests: small blocks with known coordinates, bytes laid out by hand.
#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include "shared/structured_block.hpp"

namespace towtank::test {

// A block whose coordinates are distinct, non-round numbers (so misreads show), optionally planar
// and with an IBLANK pattern using all three values.
inline StructuredBlock sample_block(const std::string& name, int ni, int nj, int nk, bool with_iblank, double seed) {
  StructuredBlock b(name, ni, nj, nk);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
        b.set_point(i, j, k, {i + 0.1 * seed + 0.013 * j, j - 0.37 * seed + 0.0071 * k * i, nk == 1 ? 0.0 : k * 1.5 + 1e-3 * seed});
  if (with_iblank) {
    std::vector<int> ib(b.point_count());
    for (std::size_t n = 0; n < ib.size(); ++n) ib[n] = static_cast<int>(n % 3) - 1;  // -1, 0, 1
    b.set_iblank(ib);
  }
  return b;
}

// A block whose point (i, j, k) is at(i, j, k).
inline StructuredBlock block_of(const std::string& name, int ni, int nj, int nk, const std::function<Eigen::Vector3d(int, int, int)>& at) {
  StructuredBlock b(name, ni, nj, nk);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) b.set_point(i, j, k, at(i, j, k));
  return b;
}

// Byte layout by hand: integers and reals appended in a chosen byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian) : big_(big_endian) {}
  Bytes& i32(std::int32_t v) { return put(static_cast<std::uint32_t>(v), 4); }
  Bytes& i64(std::int64_t v) { return put(static_cast<std::uint64_t>(v), 8); }
  Bytes& f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    return put(u, 4);
  }
  Bytes& f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    return put(u, 8);
  }
  const std::string& str() const { return s_; }

 private:
  Bytes& put(std::uint64_t v, int n) {
    for (int b = 0; b < n; ++b) {
      const int shift = big_ ? 8 * (n - 1 - b) : 8 * b;
      s_ += static_cast<char>((v >> shift) & 0xFF);
    }
    return *this;
  }
  bool big_;
  std::string s_;
};

}  // namespace towtank::test
