#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <boost/beast/http/verb.hpp>

#include "server/net/handler.hpp"
#include "server/net/target.hpp"

namespace hamr::server::net {

// What a route handler sees: the request, its parsed target and the values
// of the pattern's {param} segments (percent-decoded).
struct RouteContext {
  const Request& request;
  const Target& target;
  std::map<std::string, std::string, std::less<>> params;

  // The value of path parameter `name`; empty if the pattern has none.
  [[nodiscard]] std::string_view param(std::string_view name) const;
};

using RouteHandler = std::function<Response(const RouteContext&)>;

// Routes requests by method and path pattern ("/api/v1/matches/{id}/robots";
// a {name} segment matches any one non-empty segment). A pure function of the
// request: no sockets, so handlers are tested directly.
// - A target that does not parse: 400 request.invalid.
// - No pattern matches: the fallback (if set) handles it, else 404
//   route.not_found.
// - A pattern matches but not the method: 405 method.not_allowed with an
//   Allow header listing the methods of every matching pattern.
// - HEAD is answered by a GET route with the body removed and the GET body's
//   Content-Length kept.
// Routes are tried in the order added; the first with the method wins.
// Thread-safety: add routes before serving; handle() is const and may then
// run on many threads at once.
class Router {
 public:
  // Adds a route. `pattern` must start with '/'.
  void add(boost::beast::http::verb method, std::string_view pattern, RouteHandler handler);

  // Handles requests whose path no route pattern matches (e.g. StaticFiles).
  void set_fallback(HttpHandler fallback);

  // Routes `request`; never throws (a handler's exception becomes 500
  // internal).
  [[nodiscard]] Response handle(const Request& request) const;

 private:
  struct Route {
    boost::beast::http::verb method;
    std::vector<std::string> segments;
    RouteHandler handler;
  };

  [[nodiscard]] static bool match(const Route& route, const Target& target,
                                  std::map<std::string, std::string, std::less<>>& params);
  [[nodiscard]] Response dispatch(const Request& request) const;

  std::vector<Route> routes_;
  HttpHandler fallback_;
};

}  // namespace hamr::server::net
