#include <string>

#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/api/openapi_document.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

std::vector<Route> health_routes(MatchService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::get, "/api/v1/health", Access::Public,
                    [&service](const net::RouteContext&) {
                      auto running = service.matches_running();
                      if (!running) {
                        return error_response(running.error());
                      }
                      return net::json_response(http::status::ok,
                                                {{"status", "ok"},
                                                 {"version", "0.1.0"},
                                                 {"matches_running", *running}});
                    }});
  routes.push_back({http::verb::get, "/api/v1/openapi.json", Access::Public,
                    [](const net::RouteContext&) {
                      return net::text_response(http::status::ok,
                                                std::string(openapi_document()),
                                                "application/json");
                    }});
  return routes;
}

}  // namespace hamr::server::api::handlers
