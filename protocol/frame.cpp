#include "protocol/frame.hpp"

#include <boost/crc.hpp>

namespace towtank::protocol {
namespace {
constexpr std::uint8_t kMagic[4] = {'T', 'T', 'K', 'P'};
}

const char* to_string(MessageType t) {
  switch (t) {
    case MessageType::Hello: return "HELLO";
    case MessageType::Motion: return "MOTION";
    case MessageType::Ready: return "READY";
    case MessageType::Error: return "ERROR";
    case MessageType::Shutdown: return "SHUTDOWN";
  }
  return "?";
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  boost::crc_32_type crc;
  crc.process_bytes(data, size);
  return crc.checksum();
}

std::vector<std::uint8_t> encode_frame(MessageType type, std::uint64_t sequence, const std::vector<std::uint8_t>& payload) {
  if (payload.size() > kMaxPayload)
    throw ProtocolError("a " + std::string(to_string(type)) + " message of " + std::to_string(payload.size()) +
                        " bytes exceeds the frame limit of " + std::to_string(kMaxPayload));
  ByteWriter w;
  w.raw(kMagic, 4);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(type));
  w.u64(sequence);
  w.u32(static_cast<std::uint32_t>(payload.size()));
  w.u32(crc32(payload.data(), payload.size()));
  w.raw(payload.data(), payload.size());
  return w.take();
}

FrameHeader decode_header(const std::uint8_t* header) {
  for (int b = 0; b < 4; ++b)
    if (header[b] != kMagic[b]) throw ProtocolError("not a towtank frame (bad magic): the peer is not speaking this protocol");
  ByteReader r(header + 4, kHeaderSize - 4, "frame header");
  FrameHeader h;
  h.version = r.u16("version");
  if (h.version != kProtocolVersion)
    throw ProtocolError("protocol version " + std::to_string(h.version) + " from the peer, this build speaks version " +
                        std::to_string(kProtocolVersion) + ": run towtank and suggar_like of the same build");
  const std::uint16_t type = r.u16("type");
  if (type < 1 || type > 5) throw ProtocolError("unknown message type " + std::to_string(type));
  h.type = static_cast<MessageType>(type);
  h.sequence = r.u64("sequence");
  h.length = r.u32("length");
  if (h.length > kMaxPayload)
    throw ProtocolError("a frame announces " + std::to_string(h.length) + " payload bytes, above the limit of " +
                        std::to_string(kMaxPayload));
  h.crc = r.u32("crc");
  return h;
}

Frame check_payload(const FrameHeader& header, std::vector<std::uint8_t> payload) {
  if (payload.size() != header.length) throw ProtocolError("truncated frame: payload shorter than its header says");
  if (crc32(payload.data(), payload.size()) != header.crc)
    throw ProtocolError(std::string("bad CRC on a ") + to_string(header.type) + " frame (sequence " +
                        std::to_string(header.sequence) + "): the message was damaged");
  return {header.type, header.sequence, std::move(payload)};
}

Frame decode_frame(const std::uint8_t* data, std::size_t size, std::size_t* used) {
  if (size < kHeaderSize) throw ProtocolError("truncated frame: " + std::to_string(size) + " of 24 header bytes");
  const FrameHeader h = decode_header(data);
  if (size - kHeaderSize < h.length)
    throw ProtocolError("truncated frame: " + std::to_string(size - kHeaderSize) + " of " + std::to_string(h.length) +
                        " payload bytes");
  if (used) *used = kHeaderSize + h.length;
  return check_payload(h, std::vector<std::uint8_t>(data + kHeaderSize, data + kHeaderSize + h.length));
}

}  // namespace towtank::protocol
