#include "server/match/command_placeholders.hpp"

#include <algorithm>

namespace hamr::server::match {
namespace {

std::optional<std::string_view> placeholder_value(std::string_view name,
                                                  const PlaceholderValues& values) {
  if (name == "host") return values.host;
  if (name == "port") return values.port;
  if (name == "coach_port") return values.coach_port;
  if (name == "olcoach_port") return values.olcoach_port;
  if (name == "team") return values.team;
  if (name == "log_dir") return values.log_dir;
  return std::nullopt;
}

}  // namespace

std::optional<std::string> unknown_placeholder(std::string_view text) {
  for (std::size_t open = text.find('{'); open != std::string_view::npos;
       open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) {
      return std::string("{");
    }
    const std::string_view name = text.substr(open + 1, close - open - 1);
    if (std::find(kPlaceholderNames.begin(), kPlaceholderNames.end(), name) ==
        kPlaceholderNames.end()) {
      return std::string(text.substr(open, close - open + 1));
    }
  }
  return std::nullopt;
}

std::string expand_placeholders(std::string_view text, const PlaceholderValues& values) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('{', at);
    const std::size_t close =
        open == std::string_view::npos ? std::string_view::npos : text.find('}', open);
    if (close == std::string_view::npos) {
      out += text.substr(at);
      break;
    }
    out += text.substr(at, open - at);
    const std::string_view name = text.substr(open + 1, close - open - 1);
    if (const auto value = placeholder_value(name, values)) {
      out += *value;
    } else {
      out += text.substr(open, close - open + 1);
    }
    at = close + 1;
  }
  return out;
}

}  // namespace hamr::server::match
