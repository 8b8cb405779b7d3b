#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

namespace hamr::cli::net {

// Where the manager listens: an http:// URL split into host, port and an
// optional path prefix that every API target is appended to.
struct Url {
  std::string host;
  std::uint16_t port = 80;
  // "" or a prefix starting with '/' and without a trailing '/'.
  std::string prefix;
  friend bool operator==(const Url&, const Url&) = default;
};

// Parses "http://HOST[:PORT][/PREFIX]". Refuses other schemes (hamrctl
// speaks plain HTTP), an empty host and ports outside 1..65535; the error
// says which part is wrong.
[[nodiscard]] tl::expected<Url, std::string> parse_url(std::string_view text);

// `text` percent-encoded for a query value or a path segment (RFC 3986
// unreserved characters stay as they are).
[[nodiscard]] std::string percent_encode(std::string_view text);

}  // namespace hamr::cli::net
