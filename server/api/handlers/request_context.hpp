#pragma once

#include <cstdint>
#include <string>

#include <boost/beast/http/status.hpp>
#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/api/list_query.hpp"
#include "server/net/handler.hpp"
#include "server/net/router.hpp"
#include "server/store/robot_id.hpp"

namespace hamr::server::api::handlers {

// Helpers every handler shares: reading the parts of a routed request and
// rendering results. Stateless functions.

// The error as the contract's JSON body with its status.
[[nodiscard]] net::Response error_response(const ApiError& error);

// `result` with `status`, or its error.
[[nodiscard]] net::Response render(const tl::expected<nlohmann::json, ApiError>& result,
                                   boost::beast::http::status status);

// The body as JSON: an empty body is {}; anything that does not parse is
// 400 request.bad_json (with the parser's position).
[[nodiscard]] tl::expected<nlohmann::json, ApiError> json_body(const net::RouteContext& context);

// The {id} path segment: a match id (positive integer), else 404
// match.not_found.
[[nodiscard]] tl::expected<std::int64_t, ApiError> match_id(const net::RouteContext& context);

// The {robot} path segment: left-N/right-N, else 404 robot.not_found.
[[nodiscard]] tl::expected<store::RobotId, ApiError> robot_id(const net::RouteContext& context);

// The {task} path segment: 1..99, else 404 task.not_found.
[[nodiscard]] tl::expected<int, ApiError> task_id(const net::RouteContext& context);

// The target's query parameters.
[[nodiscard]] QueryParams query(const net::RouteContext& context);

}  // namespace hamr::server::api::handlers
