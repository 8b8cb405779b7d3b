#include "server/api/handlers/stream_handler.hpp"

#include <charconv>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "server/api/handlers/request_context.hpp"
#include "server/net/target.hpp"

namespace hamr::server::api::handlers {

namespace {

constexpr std::size_t kMaxTelemetryKinds = 32;
constexpr std::size_t kMaxTelemetryKindLength = 32;
constexpr const char* kTelemetryKindsRule =
    "must be a comma-separated list of at most 32 telemetry event kinds (a-z and _, up to 32 "
    "characters each), or empty for none";

// The kinds of `telemetry=a,b,c`; an empty value is the empty set (no
// telemetry); nullopt when a kind is malformed or there are too many.
std::optional<std::set<std::string, std::less<>>> parse_telemetry_kinds(std::string_view value) {
  std::set<std::string, std::less<>> kinds;
  if (value.empty()) {
    return kinds;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = value.find(',', start);
    const auto kind = value.substr(start, comma == std::string_view::npos ? value.npos : comma - start);
    const bool well_formed = !kind.empty() && kind.size() <= kMaxTelemetryKindLength &&
                             kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == kind.npos;
    if (!well_formed) {
      return std::nullopt;
    }
    kinds.emplace(kind);
    if (kinds.size() > kMaxTelemetryKinds) {
      return std::nullopt;
    }
    if (comma == std::string_view::npos) {
      return kinds;
    }
    start = comma + 1;
  }
}

}  // namespace

tl::expected<net::Subscription, net::Response> stream_upgrade(MatchService& service,
                                                              const net::Request& request) {
  const auto raw = request.message.target();
  const auto target = net::parse_target(std::string_view(raw.data(), raw.size()));
  if (!target) {
    return tl::make_unexpected(error_response(ApiError::invalid({FieldError{"target", target.error()}})));
  }
  if (target->path != kStreamPath) {
    return tl::make_unexpected(error_response(ApiError::route_not_found(target->path)));
  }
  std::optional<std::int64_t> match;
  std::optional<std::set<std::string, std::less<>>> telemetry_kinds;
  std::vector<FieldError> errors;
  for (const auto& [name, value] : target->query) {
    if (name == "match") {
      std::int64_t id = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), id);
      if (value.empty() || error != std::errc() || end != value.data() + value.size() || id < 1) {
        errors.push_back(FieldError{"match", "must be a match id (a positive integer)"});
      } else {
        match = id;
      }
    } else if (name == "telemetry") {
      telemetry_kinds = parse_telemetry_kinds(value);
      if (!telemetry_kinds) {
        errors.push_back(FieldError{"telemetry", kTelemetryKindsRule});
      }
    } else if (name != "token") {
      errors.push_back(FieldError{name, "unknown query parameter"});
    }
  }
  if (!errors.empty()) {
    return tl::make_unexpected(error_response(ApiError::invalid(std::move(errors))));
  }
  auto subscription = service.subscribe(match);
  if (!subscription) {
    return tl::make_unexpected(error_response(subscription.error()));
  }
  subscription->telemetry_kinds = std::move(telemetry_kinds);
  return std::move(*subscription);
}

}  // namespace hamr::server::api::handlers
