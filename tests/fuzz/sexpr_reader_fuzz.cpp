// Fuzzes the S-expression reader: any byte string either fails with an error
// that points inside the text, or reads into values whose canonical rendering
// reads back to the same values; a Document reused across inputs reads the
// same nodes (rendered alike) and fails alike.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/reader.hpp"
#include "rcss/sexpr/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto values = hamr::rcss::sexpr::read_all(text);
  // One for the whole run, so that every read starts from a used document.
  static hamr::rcss::sexpr::Document document;
  auto read = document.read_all(text);
  if (!values) {
    if (values.error().offset > text.size() || values.error().message.empty() || read ||
        read.error().offset != values.error().offset ||
        read.error().message != values.error().message || document.root_count() != 0) {
      std::abort();
    }
    return 0;
  }
  if (!read || document.root_count() != values->size()) {
    std::abort();
  }
  for (std::size_t i = 0; i < values->size(); ++i) {
    if (hamr::rcss::sexpr::write(document.root(i)) != hamr::rcss::sexpr::write((*values)[i])) {
      std::abort();
    }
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
