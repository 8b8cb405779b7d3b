// Fuzzes the S-expression reader: any byte string either fails with an error
// that points inside the text, or reads into values whose canonical rendering
// reads back to the same values.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rcss/sexpr/reader.hpp"
#include "rcss/sexpr/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto values = hamr::rcss::sexpr::read_all(text);
  if (!values) {
    if (values.error().offset > text.size() || values.error().message.empty()) {
      std::abort();
    }
    return 0;
  }
  std::string rendered;
  for (const auto& value : *values) {
    hamr::rcss::sexpr::write_to(rendered, value);
    rendered += ' ';
  }
  hamr::rcss::sexpr::ReadLimits unbounded;
  unbounded.max_bytes = rendered.size() + 1;
  unbounded.max_nodes = static_cast<std::size_t>(-1);
  auto again = hamr::rcss::sexpr::read_all(rendered, unbounded);
  if (!again || *again != *values) {
    std::abort();
  }
  return 0;
}
