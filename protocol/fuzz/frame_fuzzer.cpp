// libFuzzer target: any bytes through the frame decoder and the message decoders. Every input must
// either decode or raise ProtocolError: no crash, no hang, no sanitizer report.
//   scripts/fuzz_protocol.sh [SECONDS]
#include <cstddef>
#include <cstdint>

#include "protocol/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace towtank::protocol;
  try {
    decode_any(decode_frame(data, size));
  } catch (const ProtocolError&) {
  }
  return 0;
}
