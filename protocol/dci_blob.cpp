#include "protocol/dci_blob.hpp"

#include <bit>
#include <type_traits>

#include "protocol/wire.hpp"

namespace towtank::protocol {

static_assert(std::endian::native == std::endian::little, "the shared-memory carrier copies arrays as they are");

namespace {

using connectivity::DomainConnectivity;
constexpr std::uint32_t kBlobMagic = 0x49434454;  // "TDCI"

template <class T>
void put_array(ByteWriter& w, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  w.u64(v.size());
  w.raw(v.data(), v.size() * sizeof(T));
}

template <class T>
std::vector<T> get_array(ByteReader& r, const char* field) {
  const std::uint64_t n = r.u64(field);
  if (n > r.left() / sizeof(T)) throw ProtocolError(std::string("DCI blob: array '") + field + "' runs past the end");
  std::vector<T> v(n);
  const std::uint8_t* p = r.raw(n * sizeof(T), field);
  std::memcpy(v.data(), p, n * sizeof(T));
  return v;
}

}  // namespace

std::vector<std::uint8_t> dci_to_blob(const DomainConnectivity& d) {
  ByteWriter w;
  std::size_t size = 64 + d.receptors.size() * sizeof(connectivity::Receptor) + d.orphans.size() * 40;
  for (const auto& g : d.iblank) size += 160 + g.size();
  if (d.pressure) size += d.receptors.size() * (sizeof(connectivity::CellWeights) + 9) + 32;
  w.reserve(size);
  w.u32(kBlobMagic);
  w.i64(d.step);
  w.i64(d.iteration);
  w.u32(std::uint32_t(d.iblank.size()));
  for (std::size_t g = 0; g < d.iblank.size(); ++g) {
    w.text(d.grid_names[g]);
    for (int a = 0; a < 3; ++a) w.u32(std::uint32_t(d.dims[g][a]));
    // iblank values are -1, 0, 1: one byte each on the wire.
    std::vector<std::int8_t> ib(d.iblank[g].begin(), d.iblank[g].end());
    put_array(w, ib);
    put_transform(w, d.transforms[g]);
  }
  put_array(w, d.receptors);
  w.u64(d.orphans.size());
  for (const auto& o : d.orphans) {
    w.u32(std::uint32_t(o.grid));
    w.u32(std::uint32_t(o.ijk.i));
    w.u32(std::uint32_t(o.ijk.j));
    w.u32(std::uint32_t(o.ijk.k));
    for (int a = 0; a < 3; ++a) w.f64(o.x[a]);
  }
  w.u8(d.pressure ? 1 : 0);
  if (d.pressure) {
    put_array(w, d.pressure->weights);
    put_array(w, d.pressure->interface_z);
    put_array(w, d.pressure->conformed);
  }
  return w.take();
}

DomainConnectivity dci_from_blob(const std::uint8_t* data, std::size_t size) {
  ByteReader r(data, size, "DCI blob");
  if (r.u32("magic") != kBlobMagic) throw ProtocolError("DCI blob: bad magic (not a DCI, or overwritten)");
  DomainConnectivity d;
  d.step = r.i64("step");
  d.iteration = r.i64("iteration");
  const std::uint32_t grids = r.count("grids", 4 + 12 + 8 + 96);
  for (std::uint32_t g = 0; g < grids; ++g) {
    d.grid_names.push_back(r.text("name", 4096));
    std::array<int, 3> n{};
    for (int a = 0; a < 3; ++a) n[a] = int(r.u32("dims"));
    d.dims.push_back(n);
    const std::vector<std::int8_t> ib = get_array<std::int8_t>(r, "iblank");
    d.iblank.emplace_back(ib.begin(), ib.end());
    if (d.iblank.back().size() != std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]))
      throw ProtocolError("DCI blob: grid " + std::to_string(g) + "'s iblank does not match its dimensions");
    d.transforms.push_back(get_transform(r, "DCI blob"));
  }
  d.receptors = get_array<connectivity::Receptor>(r, "receptors");
  const std::uint64_t orphans = r.u64("orphans");
  if (orphans > r.left() / 40) throw ProtocolError("DCI blob: the orphan list runs past the end");
  for (std::uint64_t o = 0; o < orphans; ++o) {
    connectivity::Orphan p;
    p.grid = int(r.u32("orphan grid"));
    p.ijk = {int(r.u32("orphan i")), int(r.u32("orphan j")), int(r.u32("orphan k"))};
    for (int a = 0; a < 3; ++a) p.x[a] = r.f64("orphan x");
    d.orphans.push_back(p);
  }
  for (const auto& rc : d.receptors)
    if (rc.grid < 0 || rc.grid >= int(grids) || rc.donor_grid < 0 || rc.donor_grid >= int(grids))
      throw ProtocolError("DCI blob: a receptor names a grid that is not in it");
  if (r.u8("pressure") == 1) {
    connectivity::ConformedPressure p;
    p.weights = get_array<connectivity::CellWeights>(r, "pressure_weights");
    p.interface_z = get_array<double>(r, "interface_z");
    p.conformed = get_array<std::uint8_t>(r, "conformed");
    d.pressure = std::move(p);
  }
  r.expect_end();
  return d;
}

std::vector<std::uint8_t> level_set_to_blob(const std::vector<std::vector<double>>& phi) {
  ByteWriter w;
  w.u32(std::uint32_t(phi.size()));
  for (const auto& g : phi) put_array(w, g);
  return w.take();
}

std::vector<std::vector<double>> level_set_from_blob(const std::uint8_t* data, std::size_t size) {
  ByteReader r(data, size, "level-set blob");
  std::vector<std::vector<double>> phi(r.count("grids", 8));
  for (auto& g : phi) g = get_array<double>(r, "phi");
  r.expect_end();
  return phi;
}

}  // namespace towtank::protocol
