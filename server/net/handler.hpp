#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <tl/expected.hpp>

#include "server/net/hub_message.hpp"
#include "server/net/response_body.hpp"

namespace hamr::server::net {

// The HTTP response every handler returns. The session sets its version and
// keep-alive from the request and computes Content-Length when the handler
// left it unset and the body is not chunked, so handlers only fill status,
// headers and body. The body is text, or a BodySource streamed
// (response_body.hpp).
using Response = boost::beast::http::response<ResponseBody>;

// One parsed HTTP request as the session hands it to the application: the
// whole message (body read up to the session's body limit) plus the peer.
struct Request {
  boost::beast::http::request<boost::beast::http::string_body> message;
  boost::asio::ip::tcp::endpoint remote;
};

// The application's HTTP entry point: a pure function of the request, so
// routers and handlers are tested without sockets. Called on an io thread;
// it must not block for long and must be safe to call from several io
// threads at once. It must not throw: an escaping exception becomes a 500.
using HttpHandler = std::function<Response(const Request&)>;

// What an accepted WebSocket upgrade subscribes to: the EventHub topics and
// the messages sent first (e.g. a snapshot), before any published message.
// `telemetry_kinds`, when set, are the only telemetry event kinds the
// client takes: the session never queues the others (they are not drops).
struct Subscription {
  std::vector<std::string> topics;
  std::vector<HubMessage> initial;
  std::optional<std::set<std::string, std::less<>>> telemetry_kinds;
};

// Decides a WebSocket upgrade request (`websocket::is_upgrade` was true):
// either a Subscription (the handshake is accepted) or the HTTP error
// response to send instead (e.g. 401, 404). Same threading rules as
// HttpHandler.
using UpgradeHandler = std::function<tl::expected<Subscription, Response>(const Request&)>;

// The two application entry points a Server dispatches to. An empty
// `upgrade` refuses every upgrade with 404 route.not_found.
struct Handlers {
  HttpHandler http;
  UpgradeHandler upgrade;
};

}  // namespace hamr::server::net
