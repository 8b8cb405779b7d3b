#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hamr::server::store {

// The top-level fields of one telemetry line (docs/telemetry.md: a flat JSON
// object), read in one pass into buffers that are reused from line to line:
// no JSON DOM is built, and once the buffers have grown to the longest line
// seen, parsing allocates nothing. This is what lets the writer thread keep
// up with hundreds of thousands of lines a second (nlohmann's parser, even
// through its SAX interface, cost the writer five times as much per line).
//
// Scalars keep their JSON type; an array of integers keeps its compact JSON
// text ("[6,7]", as nlohmann's dump() writes it); any other array, and any
// object, only its type (callers that need one parse the line as a DOM).
// What is valid JSON, and every value read, is exactly as nlohmann's parser
// has it (tests/server/store/telemetry_fields_test.cpp compares the two),
// so a line means the same here as in the rest of the manager.
//
// A plain value owned by its user (the Recorder). Not thread-safe. The
// views it hands out stay valid until the next parse().
class TelemetryFields {
 public:
  enum class Shape {
    Object,       // a JSON object: fields() are its members
    NotAnObject,  // valid JSON, but an array, string, number, ...
    NotJson,      // not valid JSON (syntax, invalid UTF-8, trailing bytes)
  };

  enum class Type {
    Null,
    Boolean,
    Integer,
    Unsigned,
    Real,
    String,
    IntegerArray,  // an array holding integers only (or nothing)
    Array,         // any other array
    Object,
  };

  // One member of the top-level object.
  struct Field {
    std::string_view key;
    Type type = Type::Null;
    bool boolean = false;              // Boolean
    std::int64_t integer = 0;          // Integer
    std::uint64_t unsigned_value = 0;  // Unsigned (beyond int64, as nlohmann lexes it)
    double real = 0.0;                 // Real
    std::string_view text;             // String (unescaped) or IntegerArray (compact JSON)

    // Integer or Unsigned (nlohmann's is_number_integer()).
    [[nodiscard]] bool is_integer() const {
      return type == Type::Integer || type == Type::Unsigned;
    }
  };

  // Parses `line`. The fields are filled for Shape::Object only.
  Shape parse(std::string_view line);

  // The member named `key` — the last one when the key repeats, as a JSON
  // DOM keeps it — or nullptr.
  [[nodiscard]] const Field* find(std::string_view key) const;

  [[nodiscard]] const std::vector<Field>& fields() const { return fields_; }

 private:
  class Scanner;

  // Where a field's key and text live in text_ while parsing (text_ may
  // still grow, so views are made only when the line is done).
  struct Span {
    std::size_t key_offset = 0;
    std::size_t key_size = 0;
    std::size_t text_offset = 0;
    std::size_t text_size = 0;
  };

  std::vector<Field> fields_;
  std::vector<Span> spans_;
  std::string text_;        // keys, unescaped strings and array texts of the line
  std::vector<char> open_;  // containers open while a nested value is skipped
};

}  // namespace hamr::server::store
