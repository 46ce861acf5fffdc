#include "protocol/messages.hpp"

namespace towtank::protocol {
namespace {

constexpr std::size_t kMaxText = 4096;

void expect(const Frame& f, MessageType t) {
  if (f.type != t)
    throw ProtocolError(std::string("expected a ") + to_string(t) + " message, got " + to_string(f.type) + " (sequence " +
                        std::to_string(f.sequence) + ")");
}

}  // namespace

std::vector<std::uint8_t> encode(const Hello& m) {
  ByteWriter w;
  w.u16(m.protocol_version);
  w.text(m.role);
  w.u64(m.assembly_digest);
  w.text(m.carrier);
  return w.take();
}

std::vector<std::uint8_t> encode(const Motion& m) {
  ByteWriter w;
  w.i64(m.step);
  w.i64(m.iteration);
  w.f64(m.time);
  w.u32(static_cast<std::uint32_t>(m.objects.size()));
  for (const ObjectPlacement& o : m.objects) {
    w.text(o.object);
    put_transform(w, o.local);
  }
  w.u8(m.conform_free_surface ? 1 : 0);
  w.text(m.level_set);
  return w.take();
}

std::vector<std::uint8_t> encode(const Ready& m) {
  ByteWriter w;
  w.u64(m.answered);
  w.text(m.dci);
  w.u64(m.receptors);
  w.u64(m.holes);
  w.u64(m.orphans);
  w.f64(m.seconds);
  return w.take();
}

std::vector<std::uint8_t> encode(const ErrorMessage& m) {
  ByteWriter w;
  w.u32(static_cast<std::uint32_t>(m.code));
  w.text(m.text);
  return w.take();
}

Hello decode_hello(const Frame& f) {
  expect(f, MessageType::Hello);
  ByteReader r(f.payload.data(), f.payload.size(), "HELLO");
  Hello m;
  m.protocol_version = r.u16("protocol_version");
  m.role = r.text("role", 16);
  m.assembly_digest = r.u64("assembly_digest");
  m.carrier = r.text("carrier", 16);
  r.expect_end();
  return m;
}

Motion decode_motion(const Frame& f) {
  expect(f, MessageType::Motion);
  ByteReader r(f.payload.data(), f.payload.size(), "MOTION");
  Motion m;
  m.step = r.i64("step");
  m.iteration = r.i64("iteration");
  m.time = r.f64("time");
  const std::uint32_t n = r.count("objects", 4 + 12 * 8);
  for (std::uint32_t o = 0; o < n; ++o) {
    ObjectPlacement p;
    p.object = r.text("object", 256);
    p.local = get_transform(r, "MOTION");
    m.objects.push_back(std::move(p));
  }
  const std::uint8_t conform = r.u8("conform_free_surface");
  if (conform > 1) throw ProtocolError("MOTION: conform_free_surface is " + std::to_string(conform) + ", not 0 or 1");
  m.conform_free_surface = conform == 1;
  m.level_set = r.text("level_set", kMaxText);
  r.expect_end();
  return m;
}

Ready decode_ready(const Frame& f) {
  expect(f, MessageType::Ready);
  ByteReader r(f.payload.data(), f.payload.size(), "READY");
  Ready m;
  m.answered = r.u64("answered");
  m.dci = r.text("dci", kMaxText);
  m.receptors = r.u64("receptors");
  m.holes = r.u64("holes");
  m.orphans = r.u64("orphans");
  m.seconds = r.f64("seconds");
  r.expect_end();
  return m;
}

ErrorMessage decode_error(const Frame& f) {
  expect(f, MessageType::Error);
  ByteReader r(f.payload.data(), f.payload.size(), "ERROR");
  ErrorMessage m;
  const std::uint32_t code = r.u32("code");
  if (code < 1 || code > 5) throw ProtocolError("ERROR: unknown code " + std::to_string(code));
  m.code = static_cast<ErrorCode>(code);
  m.text = r.text("text", kMaxText);
  r.expect_end();
  return m;
}

void decode_any(const Frame& f) {
  switch (f.type) {
    case MessageType::Hello: decode_hello(f); break;
    case MessageType::Motion: decode_motion(f); break;
    case MessageType::Ready: decode_ready(f); break;
    case MessageType::Error: decode_error(f); break;
    case MessageType::Shutdown: break;
  }
}

}  // namespace towtank::protocol
