#include "rcss/params/param_value.hpp"

#include <limits>

#include <fmt/format.h>

#include "rcss/format/number.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::params {
namespace {

tl::expected<void, std::string> bad_value(std::string_view name, std::string_view text,
                                          std::string_view expected) {
  return tl::unexpected(fmt::format("bad value '{}' for {} (expects {})", text, name, expected));
}

}  // namespace

tl::expected<void, std::string> assign_value(bool& target, std::string_view name,
                                             std::string_view text) {
  if (text == "true" || text == "on" || text == "1") {
    target = true;
    return {};
  }
  if (text == "false" || text == "off" || text == "0") {
    target = false;
    return {};
  }
  return bad_value(name, text, "a boolean");
}

tl::expected<void, std::string> assign_value(int& target, std::string_view name,
                                             std::string_view text) {
  const auto parsed = sexpr::parse_integer(text);
  if (!parsed || *parsed < std::numeric_limits<int>::min() ||
      *parsed > std::numeric_limits<int>::max()) {
    return bad_value(name, text, "an integer");
  }
  target = static_cast<int>(*parsed);
  return {};
}

tl::expected<void, std::string> assign_value(double& target, std::string_view name,
                                             std::string_view text) {
  const auto parsed = sexpr::parse_real(text);
  if (!parsed) {
    return bad_value(name, text, "a number");
  }
  target = *parsed;
  return {};
}

tl::expected<void, std::string> assign_value(std::string& target, std::string_view,
                                             std::string_view text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    text = text.substr(1, text.size() - 2);
  }
  target.assign(text);
  return {};
}

void append_value(std::string& out, bool value) { out += value ? '1' : '0'; }
void append_value(std::string& out, int value) { format::append_integer(out, value); }
void append_value(std::string& out, double value) { format::append_number(out, value); }
void append_value(std::string& out, const std::string& value) {
  out += '"';
  out += value;
  out += '"';
}

}  // namespace hamr::rcss::params
