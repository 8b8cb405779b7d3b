#include "server/api/handlers/stream_handler.hpp"

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/api/handlers/request_context.hpp"
#include "server/net/target.hpp"

namespace hamr::server::api::handlers {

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
  return std::move(*subscription);
}

}  // namespace hamr::server::api::handlers
