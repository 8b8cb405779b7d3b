#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/match_route.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/api/match_request.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

std::vector<Route> match_routes(MatchService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::post, "/api/v1/matches", Access::Write,
                    [&service](const net::RouteContext& context) {
                      auto body = json_body(context);
                      if (!body) {
                        return error_response(body.error());
                      }
                      auto config =
                          parse_match_request(*body, service.choose_seed(), service.teams());
                      if (!config) {
                        return error_response(config.error());
                      }
                      return render(service.create_match(*config), http::status::created);
                    }});
  routes.push_back({http::verb::get, "/api/v1/teams", Access::Read,
                    [&service](const net::RouteContext& context) {
                      if (auto none = parse_no_query(query(context)); !none) {
                        return error_response(none.error());
                      }
                      return net::json_response(http::status::ok, service.teams().to_json());
                    }});
  routes.push_back({http::verb::get, "/api/v1/matches", Access::Read,
                    [&service](const net::RouteContext& context) {
                      auto list = parse_match_list_query(query(context));
                      if (!list) {
                        return error_response(list.error());
                      }
                      return render(service.list_matches(*list), http::status::ok);
                    }});
  routes.push_back({http::verb::get, "/api/v1/matches/{id}", Access::Read,
                    match_resource([&service](std::int64_t id) { return service.match(id); })});
  routes.push_back({http::verb::delete_, "/api/v1/matches/{id}", Access::Write,
                    on_match([&service](std::int64_t id, const net::RouteContext& context) {
                      if (auto none = parse_no_query(query(context)); !none) {
                        return error_response(none.error());
                      }
                      if (auto deleted = service.delete_match(id); !deleted) {
                        return error_response(deleted.error());
                      }
                      net::Response response{http::status::no_content, 11};
                      return response;
                    })});
  routes.push_back({http::verb::post, "/api/v1/matches/{id}/stop", Access::Write,
                    on_match([&service](std::int64_t id, const net::RouteContext&) {
                      return render(service.stop_match(id), http::status::accepted);
                    })});
  return routes;
}

}  // namespace hamr::server::api::handlers
