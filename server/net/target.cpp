#include "server/net/target.hpp"

#include <cstddef>

namespace hamr::server::net {
namespace {

constexpr std::size_t kMaxTargetBytes = 8192;

int hex_value(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

}  // namespace

std::optional<std::string_view> Target::query_value(std::string_view name) const {
  for (const auto& [key, value] : query) {
    if (key == name) {
      return std::string_view(value);
    }
  }
  return std::nullopt;
}

tl::expected<std::string, std::string> percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0') {
      return tl::make_unexpected(std::string("NUL byte"));
    }
    if (c == '+' && plus_is_space) {
      out.push_back(' ');
      continue;
    }
    if (c != '%') {
      out.push_back(c);
      continue;
    }
    if (i + 2 >= text.size()) {
      return tl::make_unexpected(std::string("truncated percent escape"));
    }
    const int high = hex_value(text[i + 1]);
    const int low = hex_value(text[i + 2]);
    if (high < 0 || low < 0) {
      return tl::make_unexpected(std::string("bad percent escape"));
    }
    const char decoded = static_cast<char>(high * 16 + low);
    if (decoded == '\0') {
      return tl::make_unexpected(std::string("NUL byte"));
    }
    out.push_back(decoded);
    i += 2;
  }
  return out;
}

tl::expected<Target, std::string> parse_target(std::string_view target) {
  if (target.empty() || target.front() != '/') {
    return tl::make_unexpected(std::string("target must start with '/'"));
  }
  if (target.size() > kMaxTargetBytes) {
    return tl::make_unexpected(std::string("target too long"));
  }
  if (const auto hash = target.find('#'); hash != std::string_view::npos) {
    target = target.substr(0, hash);
  }
  Target result;
  std::string_view path = target;
  std::string_view query;
  if (const auto mark = target.find('?'); mark != std::string_view::npos) {
    path = target.substr(0, mark);
    query = target.substr(mark + 1);
  }
  result.path = std::string(path);

  std::string_view rest = path.substr(1);
  if (path.size() > 1) {
    while (true) {
      const auto slash = rest.find('/');
      const auto raw = rest.substr(0, slash);
      auto decoded = percent_decode(raw, false);
      if (!decoded) {
        return tl::make_unexpected("path: " + decoded.error());
      }
      result.segments.push_back(std::move(*decoded));
      if (slash == std::string_view::npos) {
        break;
      }
      rest = rest.substr(slash + 1);
    }
  }

  while (!query.empty()) {
    const auto amp = query.find('&');
    const auto pair = query.substr(0, amp);
    if (!pair.empty()) {
      const auto eq = pair.find('=');
      auto name = percent_decode(pair.substr(0, eq), true);
      if (!name) {
        return tl::make_unexpected("query: " + name.error());
      }
      std::string value;
      if (eq != std::string_view::npos) {
        auto decoded = percent_decode(pair.substr(eq + 1), true);
        if (!decoded) {
          return tl::make_unexpected("query: " + decoded.error());
        }
        value = std::move(*decoded);
      }
      result.query.emplace_back(std::move(*name), std::move(value));
    }
    if (amp == std::string_view::npos) {
      break;
    }
    query = query.substr(amp + 1);
  }
  return result;
}

}  // namespace hamr::server::net
