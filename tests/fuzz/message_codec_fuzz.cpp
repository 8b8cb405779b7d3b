// Fuzzes the Coordinator's say-message decoder: any heard text either fails
// with a DecodeError or decodes into a message that encodes back to exactly
// the same text (the codec's strictness contract).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "agent/coordinator/message_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using hamr::agent::coordinator::MessageCodec;
  if (size < 2) {
    return 0;
  }
  const int now = data[0] * 16;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  auto message = MessageCodec::decode(text, now);
  if (!message) {
    return 0;
  }
  auto encoded = MessageCodec::encode(*message);
  if (!encoded || *encoded != text) {
    std::abort();
  }
  return 0;
}
