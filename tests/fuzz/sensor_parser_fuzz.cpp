// Fuzzes the server→client message parser: no input may crash, leak or hang
// it, and a parsed see keeps one object per listed entry.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "rcss/sensors/server_message.hpp"
#include "rcss/sexpr/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto message = hamr::rcss::sensors::parse_server_message(text);
  if (!message) {
    if (message.error().message.empty()) {
      std::abort();
    }
    return 0;
  }
  if (const auto* see = std::get_if<hamr::rcss::sensors::See>(&*message)) {
    const auto value = hamr::rcss::sexpr::read_one(text);
    if (!value || see->objects.size() + 2 != value->size()) {
      std::abort();
    }
  }
  return 0;
}
