#include "suggar_like/assembly_digest.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace towtank::connectivity {
namespace {

// Word-wise FNV-1a-style mixing (with a final avalanche): not cryptographic, only a check that
// two processes read the same data.
struct Digest {
  std::uint64_t h = 1469598103934665603ULL;
  void word(std::uint64_t w) { h = (h ^ w) * 1099511628211ULL; }
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, c + i, 8);
      word(w);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, c + i, n - i);
    word(tail ^ (std::uint64_t(n) << 56));
  }
  void text(const std::string& s) { bytes(s.data(), s.size()); }
  std::uint64_t done() const {
    std::uint64_t x = h;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    return x;
  }
};

}  // namespace

std::uint64_t assembly_digest(const Assembly& a) {
  Digest d;
  std::ifstream in(a.source, std::ios::binary);
  if (in) {
    std::stringstream s;
    s << in.rdbuf();
    d.text(s.str());
  }
  for (const AssemblyGrid& g : a.grids) {
    d.text(g.block.name());
    d.text(g.object);
    d.word(std::uint64_t(g.motion));
    for (int n : g.block.dims()) d.word(std::uint64_t(n));
    for (FaceKind f : g.faces) d.word(std::uint64_t(f));
    d.bytes(g.block.x().data(), g.block.x().size() * sizeof(double));
    d.bytes(g.block.y().data(), g.block.y().size() * sizeof(double));
    d.bytes(g.block.z().data(), g.block.z().size() * sizeof(double));
  }
  return d.done();
}

std::string digest_text(std::uint64_t digest) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(digest));
  return s;
}

}  // namespace towtank::connectivity
