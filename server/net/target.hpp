#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tl/expected.hpp>

namespace hamr::server::net {

// A request target ("/api/v1/matches/7?status=running&limit=10") split and
// percent-decoded. `path` is the raw path (not decoded, no query);
// `segments` are the decoded segments between slashes ("/" has none; an
// empty segment stays, so "/a//b/" gives "a", "", "b", ""). Query values
// decode '+' as a space; a name may appear more than once.
struct Target {
  std::string path;
  std::vector<std::string> segments;
  std::vector<std::pair<std::string, std::string>> query;

  // The first value of query parameter `name`, if present.
  [[nodiscard]] std::optional<std::string_view> query_value(std::string_view name) const;
};

// Decodes %XX escapes (and '+' as a space when `plus_is_space`). Fails on a
// truncated or non-hex escape and on a NUL byte, escaped or not.
[[nodiscard]] tl::expected<std::string, std::string> percent_decode(std::string_view text,
                                                                    bool plus_is_space);

// Parses an origin-form target ("/path?query"; a "#fragment" is ignored).
// Fails, with the reason, when it does not start with '/', is longer than
// 8 KiB, or holds a bad escape or NUL in the path or query.
[[nodiscard]] tl::expected<Target, std::string> parse_target(std::string_view target);

}  // namespace hamr::server::net
