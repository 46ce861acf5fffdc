// The solver-daemon protocol: frames and messages round-trip, damaged frames are refused with a
// clear error and no large allocation, 100,000 mutated frames pass through the decoder without a
// crash, the DCI travels intact through both carriers.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <random>

#include "protocol/carrier.hpp"
#include "protocol/dci_blob.hpp"
#include "protocol/messages.hpp"

using namespace towtank;
using namespace towtank::protocol;

namespace {

Motion sample_motion() {
  Motion m;
  m.step = 42;
  m.iteration = 3;
  m.time = 2.125;
  RigidTransform t = RigidTransform::rotation_about(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                                                   Eigen::Vector3d(0.5, 0, 0));
  t.translation += Eigen::Vector3d(0.1, -0.2, 0.3);
  m.objects = {{"hull", t}, {"rudder", RigidTransform::identity()}};
  m.conform_free_surface = true;
  m.level_set = "shm:towtank_x_phi_0:1234";
  return m;
}

connectivity::DomainConnectivity sample_dci() {
  connectivity::DomainConnectivity d;
  d.step = 7;
  d.iteration = 1;
  d.grid_names = {"a", "b"};
  d.dims = {{3, 2, 1}, {2, 2, 2}};
  d.iblank = {{1, 1, -1, 0, 1, -1}, {1, 1, 1, 1, -1, 1, 1, 1}};
  d.transforms = {RigidTransform::identity(), RigidTransform::translation_by(Eigen::Vector3d(1, 2, 3))};
  d.receptors = {{0, {2, 0, 0}, 1, {0, 0, 0}, {0.1, 0.2, 0.3, 0.4, 0, 0, 0, 0}, 0.5}, {1, {0, 0, 1}, 0, {0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0}, 2}};
  d.orphans = {{0, {2, 1, 0}, Eigen::Vector3d(1, 2, 3)}};
  return d;
}

}  // namespace

TEST_CASE("frames and messages round-trip", "[protocol]") {
  const Motion m = sample_motion();
  const auto bytes = encode_frame(MessageType::Motion, 17, encode(m));
  REQUIRE(bytes.size() == kHeaderSize + encode(m).size());
  std::size_t used = 0;
  const Frame f = decode_frame(bytes.data(), bytes.size(), &used);
  CHECK(used == bytes.size());
  CHECK(f.sequence == 17);
  const Motion back = decode_motion(f);
  CHECK(back.step == 42);
  CHECK(back.iteration == 3);
  CHECK(back.time == 2.125);
  REQUIRE(back.objects.size() == 2);
  CHECK(back.objects[0].object == "hull");
  CHECK(back.objects[0].local.is_approx(m.objects[0].local, 0));
  CHECK(back.conform_free_surface);
  CHECK(back.level_set == m.level_set);
  const Ready r{17, "file:/x/dci_1.h5", 10, 20, 1, 0.25};
  const Ready rb = decode_ready(decode_frame(encode_frame(MessageType::Ready, 5, encode(r)).data(), kHeaderSize + encode(r).size()));
  CHECK(rb.answered == 17);
  CHECK(rb.dci == r.dci);
  CHECK(rb.orphans == 1);
  const Hello h{kProtocolVersion, "solver", 0x1234567890abcdefULL, "shm"};
  const auto hb = encode_frame(MessageType::Hello, 1, encode(h));
  CHECK(decode_hello(decode_frame(hb.data(), hb.size())).assembly_digest == h.assembly_digest);
  CHECK_THROWS_WITH(decode_ready(decode_frame(hb.data(), hb.size())), Catch::Contains("expected a READY message, got HELLO"));
}

TEST_CASE("damaged frames are refused with what is wrong", "[protocol]") {
  const auto good = encode_frame(MessageType::Motion, 3, encode(sample_motion()));
  auto bad = good;
  bad[0] = 'X';
  CHECK_THROWS_WITH(decode_frame(bad.data(), bad.size()), Catch::Contains("bad magic"));
  bad = good;
  bad[4] = 2;
  CHECK_THROWS_WITH(decode_frame(bad.data(), bad.size()), Catch::Contains("protocol version 2") && Catch::Contains("same build"));
  bad = good;
  bad[6] = 77;
  CHECK_THROWS_WITH(decode_frame(bad.data(), bad.size()), Catch::Contains("unknown message type 77"));
  bad = good;
  bad[16] = bad[17] = bad[18] = bad[19] = 0xff;  // a 4 GiB payload announced: refused before any allocation
  CHECK_THROWS_WITH(decode_frame(bad.data(), bad.size()), Catch::Contains("above the limit"));
  bad = good;
  bad[kHeaderSize + 3] ^= 0x10;
  CHECK_THROWS_WITH(decode_frame(bad.data(), bad.size()), Catch::Contains("bad CRC"));
  CHECK_THROWS_WITH(decode_frame(good.data(), good.size() - 1), Catch::Contains("truncated frame"));
  CHECK_THROWS_WITH(decode_frame(good.data(), 10), Catch::Contains("truncated frame"));
  // A payload whose fields claim more than there is, with a valid CRC.
  ByteWriter w;
  w.i64(1);
  w.i64(0);
  w.f64(0);
  w.u32(1000000);  // a million objects in a few bytes
  const auto liar = encode_frame(MessageType::Motion, 1, w.bytes());
  CHECK_THROWS_WITH(decode_motion(decode_frame(liar.data(), liar.size())), Catch::Contains("claims 1000000 items"));
  ByteWriter nan;
  nan.i64(1);
  nan.i64(0);
  nan.f64(0);
  nan.u32(1);
  nan.text("hull");
  for (int n = 0; n < 12; ++n) nan.f64(n == 0 ? 2.0 : 0.0);  // not a rotation
  nan.u8(0);
  nan.text("");
  const auto skew = encode_frame(MessageType::Motion, 1, nan.bytes());
  CHECK_THROWS_WITH(decode_motion(decode_frame(skew.data(), skew.size())), Catch::Contains("not a proper rotation"));
}

TEST_CASE("100,000 mutated frames go through the decoder without a crash", "[protocol][fuzz]") {
  std::mt19937_64 rng(2026);
  std::vector<std::vector<std::uint8_t>> seeds = {
      encode_frame(MessageType::Motion, 9, encode(sample_motion())),
      encode_frame(MessageType::Ready, 9, encode(Ready{9, "file:/tmp/dci_1.h5", 1, 2, 3, 0.5})),
      encode_frame(MessageType::Hello, 1, encode(Hello{kProtocolVersion, "daemon", 77, "file"})),
      encode_frame(MessageType::Error, 2, encode(ErrorMessage{ErrorCode::UnknownObject, "no such object"})),
      encode_frame(MessageType::Shutdown, 3, {}),
  };
  std::size_t refused = 0, accepted = 0;
  for (int n = 0; n < 100000; ++n) {
    std::vector<std::uint8_t> f = seeds[std::size_t(n) % seeds.size()];
    const int kind = int(rng() % 5);
    if (kind == 0) {  // flip bits
      for (int b = 0; b < 1 + int(rng() % 4); ++b) f[rng() % f.size()] ^= std::uint8_t(1u << (rng() % 8));
    } else if (kind == 1) {  // truncate
      f.resize(rng() % f.size());
    } else if (kind == 2) {  // random bytes, correct CRC: reaches the message decoders
      for (std::size_t b = kHeaderSize; b < f.size(); ++b)
        if (rng() % 4 == 0) f[b] = std::uint8_t(rng());
      const std::uint32_t crc = crc32(f.data() + kHeaderSize, f.size() - kHeaderSize);
      for (int b = 0; b < 4; ++b) f[20 + std::size_t(b)] = std::uint8_t(crc >> (8 * b));
    } else if (kind == 3) {  // length field
      const std::uint32_t len = std::uint32_t(rng());
      for (int b = 0; b < 4; ++b) f[16 + std::size_t(b)] = std::uint8_t(len >> (8 * b));
    } else {  // garbage
      f.assign(rng() % 200, 0);
      for (auto& c : f) c = std::uint8_t(rng());
    }
    try {
      decode_any(decode_frame(f.data(), f.size()));
      ++accepted;
    } catch (const ProtocolError&) {
      ++refused;
    }
  }
  CHECK(refused + accepted == 100000);
  CHECK(refused > 60000);
}

TEST_CASE("the DCI and the level set travel intact through both carriers", "[protocol]") {
  const connectivity::DomainConnectivity d = sample_dci();
  const auto dir = std::filesystem::temp_directory_path() / ("carrier_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* kind : {"file", "shm"}) {
    INFO(kind);
    auto c = make_carrier(kind, dir.string());
    for (std::uint64_t seq : {1, 2, 3}) {
      const std::string where = c->put_dci(d, seq);
      CHECK(where.rfind(std::string(kind) + ":", 0) == 0);
      const connectivity::DomainConnectivity back = c->get_dci(where);
      CHECK(back.iblank == d.iblank);
      CHECK(back.step == 7);
      REQUIRE(back.receptors.size() == 2);
      CHECK(back.receptors[0].weights == d.receptors[0].weights);
      CHECK(back.receptors[1].donor_grid == 0);
      REQUIRE(back.orphans.size() == 1);
      CHECK(back.orphans[0].x == d.orphans[0].x);
      CHECK(back.transforms[1].translation == d.transforms[1].translation);
    }
    const std::vector<std::vector<double>> phi = {{1, -2, 3.5}, {0.25}};
    CHECK(c->get_level_set(c->put_level_set(phi, 4)) == phi);
    c->cleanup();
    CHECK_THROWS_AS(c->get_dci(std::string(kind) == "file" ? "file:" + (dir / "dci_1.h5").string() : "shm:towtank_none:10"), ProtocolError);
  }
  std::filesystem::remove_all(dir);
  auto blob = dci_to_blob(d);
  CHECK_THROWS_AS(dci_from_blob(blob.data(), blob.size() - 3), ProtocolError);
  blob[0] ^= 1;
  CHECK_THROWS_WITH(dci_from_blob(blob.data(), blob.size()), Catch::Contains("bad magic"));
}
