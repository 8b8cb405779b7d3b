#pragma once

#include <tl/expected.hpp>

#include "server/api/match_service.hpp"
#include "server/net/handler.hpp"

namespace hamr::server::api::handlers {

// The path of the WebSocket stream.
inline constexpr const char* kStreamPath = "/api/v1/stream";

// Decides a WebSocket upgrade of GET /api/v1/stream?match=ID (credentials
// already checked): the subscription of that match (every match's status
// messages without `match`), 404 route.not_found for another path, 400
// request.invalid for a bad query, 404 match.not_found for an unknown match.
[[nodiscard]] tl::expected<net::Subscription, net::Response> stream_upgrade(
    MatchService& service, const net::Request& request);

}  // namespace hamr::server::api::handlers
