#pragma once

#include <cstdint>

#include <boost/beast/http/status.hpp>

#include "server/api/handlers/request_context.hpp"

namespace hamr::server::api::handlers {

// Handlers of the routes under /api/v1/matches/{id}: the path is read once
// here so each route states only what it does with it. Each returns a
// RouteHandler holding a copy of `act`/`read`; what those capture must
// outlive the routes. Thread-safety is that of what they capture.

// Answers 404 match.not_found for a bad {id}, else act(id, context).
template <typename Act>
net::RouteHandler on_match(Act act) {
  return [act](const net::RouteContext& context) -> net::Response {
    auto id = match_id(context);
    if (!id) {
      return error_response(id.error());
    }
    return act(*id, context);
  };
}

// As on_match, then reads one more path segment with `part` (a function
// RouteContext -> tl::expected<T, ApiError>, e.g. robot_id, task_id) and
// answers its error, else act(id, value, context).
template <typename Part, typename Act>
net::RouteHandler on_match_part(Part part, Act act) {
  return on_match([part, act](std::int64_t id, const net::RouteContext& context) -> net::Response {
    auto value = part(context);
    if (!value) {
      return error_response(value.error());
    }
    return act(id, *value, context);
  });
}

// A GET of one resource of a match that takes no query parameters:
// read(id) (a tl::expected<nlohmann::json, ApiError>) rendered with 200.
template <typename Read>
net::RouteHandler match_resource(Read read) {
  return on_match([read](std::int64_t id, const net::RouteContext& context) -> net::Response {
    if (auto none = parse_no_query(query(context)); !none) {
      return error_response(none.error());
    }
    return render(read(id), boost::beast::http::status::ok);
  });
}

}  // namespace hamr::server::api::handlers
