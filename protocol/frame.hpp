#pragma once
// The frame every message travels in (docs/protocol.md):
//   magic "TTKP" (4 bytes) | version u16 | type u16 | sequence u64 | payload length u32 | CRC-32 of
//   the payload u32 | payload
// all little-endian, 24 header bytes. A decoder rejects, before it allocates anything, a wrong
// magic, a version it does not speak, an unknown type and a length above kMaxPayload; after the
// payload, a CRC that does not match.
#include <array>
#include <cstdint>
#include <vector>

#include "protocol/wire.hpp"

namespace towtank::protocol {

constexpr std::uint16_t kProtocolVersion = 1;
constexpr std::size_t kHeaderSize = 24;
constexpr std::uint32_t kMaxPayload = 1u << 20;  // control messages only: bulk data goes by carrier

enum class MessageType : std::uint16_t { Hello = 1, Motion = 2, Ready = 3, Error = 4, Shutdown = 5 };
const char* to_string(MessageType t);

struct FrameHeader {
  std::uint16_t version = kProtocolVersion;
  MessageType type = MessageType::Hello;
  std::uint64_t sequence = 0;
  std::uint32_t length = 0;
  std::uint32_t crc = 0;
};

struct Frame {
  MessageType type = MessageType::Hello;
  std::uint64_t sequence = 0;
  std::vector<std::uint8_t> payload;
};

std::uint32_t crc32(const std::uint8_t* data, std::size_t size);
std::vector<std::uint8_t> encode_frame(MessageType type, std::uint64_t sequence, const std::vector<std::uint8_t>& payload);
// Validates the 24 header bytes (ProtocolError saying what is wrong).
FrameHeader decode_header(const std::uint8_t* header);
// Checks the payload against the header's length and CRC.
Frame check_payload(const FrameHeader& header, std::vector<std::uint8_t> payload);
// A whole frame from a buffer (the fuzz test's entry point); `used` receives the bytes consumed.
Frame decode_frame(const std::uint8_t* data, std::size_t size, std::size_t* used = nullptr);

}  // namespace towtank::protocol
