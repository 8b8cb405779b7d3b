#include "rcss/sexpr/value.hpp"

#include <charconv>
#include <cmath>
#include <utility>

namespace hamr::rcss::sexpr {

Value::Value(Kind kind, std::string text, std::vector<Value> items)
    : kind_(kind), text_(std::move(text)), items_(std::move(items)) {}

Value Value::symbol(std::string text) { return Value(Kind::Symbol, std::move(text), {}); }

Value Value::string(std::string text) { return Value(Kind::String, std::move(text), {}); }

Value Value::list(std::vector<Value> items) { return Value(Kind::List, {}, std::move(items)); }

bool Value::is_symbol(std::string_view name) const {
  return kind_ == Kind::Symbol && text_ == name;
}

std::string_view Value::head() const {
  if (kind_ != Kind::List || items_.empty() || !items_.front().is_symbol()) {
    return {};
  }
  return items_.front().text();
}

std::optional<double> Value::as_double() const {
  if (kind_ != Kind::Symbol) {
    return std::nullopt;
  }
  return parse_real(text_);
}

std::optional<long> Value::as_int() const {
  if (kind_ != Kind::Symbol) {
    return std::nullopt;
  }
  return parse_integer(text_);
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the run of digits starting at `pos`.
std::size_t digits_at(std::string_view text, std::size_t pos) {
  std::size_t end = pos;
  while (end < text.size() && is_digit(text[end])) {
    ++end;
  }
  return end - pos;
}

// Checks the shape rcssserver's flex scanner gives numbers; from_chars alone
// would also take "inf", "nan" and "100.".
bool has_real_shape(std::string_view text) {
  std::size_t pos = 0;
  if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
    ++pos;
  }
  const std::size_t int_digits = digits_at(text, pos);
  pos += int_digits;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    const std::size_t frac_digits = digits_at(text, pos);
    if (frac_digits == 0) {
      return false;
    }
    pos += frac_digits;
  } else if (int_digits == 0) {
    return false;
  }
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    ++pos;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
      ++pos;
    }
    const std::size_t exp_digits = digits_at(text, pos);
    if (exp_digits == 0) {
      return false;
    }
    pos += exp_digits;
  }
  return pos == text.size();
}

}  // namespace

std::optional<double> parse_real(std::string_view text) {
  if (!has_real_shape(text)) {
    return std::nullopt;
  }
  const char* first = text.data();
  if (*first == '+') {
    ++first;
  }
  double result = 0.0;
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), result);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(result)) {
    return std::nullopt;
  }
  return result;
}

std::optional<long> parse_integer(std::string_view text) {
  std::size_t pos = 0;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    pos = 1;
  }
  if (pos == text.size() || digits_at(text, pos) != text.size() - pos) {
    return std::nullopt;
  }
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  long result = 0;
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), result);
  if (error != std::errc{} || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return result;
}

}  // namespace hamr::rcss::sexpr
