#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

namespace hamr::agent::telemetry {

struct Field;

// One value of a telemetry field: an integer, a real, a boolean, null (the
// default), a string (viewed, not copied) or an object of further fields
// (viewed). The views must outlive the emit_fields() call that renders
// them; that is all a FieldValue is for, so it converts implicitly from
// each kind.
class FieldValue {
 public:
  enum class Kind { Signed, Unsigned, Real, Boolean, Null, String, Object };

  FieldValue() : kind_(Kind::Null) {}
  template <std::signed_integral T>
  FieldValue(T value) : kind_(Kind::Signed), signed_(value) {}  // NOLINT(runtime/explicit)
  template <std::unsigned_integral T>
    requires(!std::same_as<T, bool>)
  FieldValue(T value) : kind_(Kind::Unsigned), unsigned_(value) {}  // NOLINT(runtime/explicit)
  FieldValue(double value) : kind_(Kind::Real), real_(value) {}  // NOLINT(runtime/explicit)
  FieldValue(bool value) : kind_(Kind::Boolean), boolean_(value) {}  // NOLINT(runtime/explicit)
  FieldValue(std::nullptr_t) : kind_(Kind::Null) {}  // NOLINT(runtime/explicit)
  FieldValue(std::string_view text) : kind_(Kind::String), text_(text) {}  // NOLINT
  FieldValue(const char* text) : kind_(Kind::String), text_(text) {}  // NOLINT
  FieldValue(const std::string& text) : kind_(Kind::String), text_(text) {}  // NOLINT
  FieldValue(std::span<const Field> object) : kind_(Kind::Object), object_(object) {}  // NOLINT

  Kind kind() const { return kind_; }

  // Appends the value as JSON, byte for byte what nlohmann's dump(-1, ' ',
  // false, error_handler_t::replace) writes for the same value: reals in
  // its shortest round-trip form (`75.0`, `1e-07`), non-finite reals as
  // null, strings escaped the same way with invalid UTF-8 replaced by
  // U+FFFD, object keys sorted.
  void append_json(std::string& out) const;

 private:
  Kind kind_;
  union {
    std::int64_t signed_;
    std::uint64_t unsigned_;
    double real_;
    bool boolean_;
  };
  std::string_view text_;
  std::span<const Field> object_;
};

// A key and its value; `key` is viewed (string literals in practice).
struct Field {
  std::string_view key;
  FieldValue value;
};

// Appends `{"key":value,...}` with the keys of `first` and then `second`
// sorted as nlohmann's std::map sorts them; a key that appears more than
// once keeps its first value (so `first` wins over `second`). Byte for byte
// nlohmann's dump of the same object (see FieldValue::append_json).
void append_json_object(std::string& out, std::span<const Field> first,
                        std::span<const Field> second = {});

// Appends `text` as a JSON string literal, escaped as nlohmann escapes it.
void append_json_string(std::string& out, std::string_view text);

}  // namespace hamr::agent::telemetry
