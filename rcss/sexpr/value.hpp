#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamr::rcss::sexpr {

// One node of an RCSS S-expression: a bare symbol (`dash`, `100`, `-0.5`),
// a double-quoted string (`"hello"`, stored without the quotes) or a list of
// nodes. Numbers stay symbols; as_double()/as_int() read them on demand, so a
// value keeps exactly the text it was read from.
//
// A Value owns its children. It is a plain value type: copyable, movable,
// not synchronized.
class Value {
 public:
  enum class Kind { Symbol, String, List };

  static Value symbol(std::string text);
  static Value string(std::string text);
  static Value list(std::vector<Value> items = {});

  Kind kind() const { return kind_; }
  bool is_list() const { return kind_ == Kind::List; }
  bool is_atom() const { return kind_ != Kind::List; }
  bool is_symbol() const { return kind_ == Kind::Symbol; }
  bool is_string() const { return kind_ == Kind::String; }
  // True when this is the symbol `name`.
  bool is_symbol(std::string_view name) const;

  // Text of an atom (a string without its quotes); empty for a list.
  const std::string& text() const { return text_; }

  // Children of a list; empty for an atom.
  const std::vector<Value>& items() const { return items_; }
  std::vector<Value>& items() { return items_; }
  std::size_t size() const { return items_.size(); }
  const Value& operator[](std::size_t index) const { return items_[index]; }
  void push_back(Value item) { items_.push_back(std::move(item)); }

  // The first child's text when this is a list that starts with a symbol,
  // e.g. "dash" for `(dash 100)`; empty otherwise.
  std::string_view head() const;

  // The atom read as a number, in the forms rcssserver's scanner accepts:
  // `[+-]?digits`, `[+-]?digits?.digits`, with an optional exponent. Empty
  // for lists, strings and anything else (`100.`, `1e`, `abc`, overflow).
  std::optional<double> as_double() const;
  // The atom read as an integer (`[+-]?digits` only).
  std::optional<long> as_int() const;

  friend bool operator==(const Value&, const Value&) = default;

 private:
  Value(Kind kind, std::string text, std::vector<Value> items);

  Kind kind_ = Kind::List;
  std::string text_;
  std::vector<Value> items_;
};

// Reads `text` as an RCSS number (see Value::as_double).
std::optional<double> parse_real(std::string_view text);
// Reads `text` as an RCSS integer (see Value::as_int).
std::optional<long> parse_integer(std::string_view text);

}  // namespace hamr::rcss::sexpr
