// libFuzzer target: any bytes through the frame decoder and the message decoders. Every input must
// either decode or raise ProtocolError: no crash, no hang, no sanitizer report.
//   scripts/fuzz_protocol.sh [SECONDS]
#include <cstddef>
#include <cstdint>

#include "protocol/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace towtank::protocol;
  try {
    const Frame f = decode_frame(data, size);
    switch (f.type) {
      case MessageType::Hello: decode_hello(f); break;
      case MessageType::Motion: decode_motion(f); break;
      case MessageType::Ready: decode_ready(f); break;
      case MessageType::Error: decode_error(f); break;
      case MessageType::Shutdown: break;
    }
  } catch (const ProtocolError&) {
  }
  return 0;
}
