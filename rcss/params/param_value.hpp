#pragma once

#include <string>
#include <string_view>

#include <tl/expected.hpp>

namespace hamr::rcss::params {

// Reading and printing one parameter value, shared by the parameter tables
// (ServerParams, PlayerParams). Stateless functions.

// Parses `text` into `target` (bool: true/false/on/off/1/0; int: decimal
// digits within int range; double: an RCSS number; string: anything, one
// pair of surrounding double quotes dropped). On error `target` is
// unchanged and the message reads "bad value 'TEXT' for NAME (expects …)".
[[nodiscard]] tl::expected<void, std::string> assign_value(bool& target, std::string_view name,
                                                           std::string_view text);
[[nodiscard]] tl::expected<void, std::string> assign_value(int& target, std::string_view name,
                                                           std::string_view text);
[[nodiscard]] tl::expected<void, std::string> assign_value(double& target, std::string_view name,
                                                           std::string_view text);
[[nodiscard]] tl::expected<void, std::string> assign_value(std::string& target,
                                                           std::string_view name,
                                                           std::string_view text);

// Appends `value` as rcssserver prints it in parameter messages: booleans as
// 0/1, numbers in its %g format, strings double-quoted.
void append_value(std::string& out, bool value);
void append_value(std::string& out, int value);
void append_value(std::string& out, double value);
void append_value(std::string& out, const std::string& value);

}  // namespace hamr::rcss::params
