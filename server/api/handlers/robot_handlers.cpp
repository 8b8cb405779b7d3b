#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/match_route.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

std::vector<Route> robot_routes(MatchService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/robots", Access::Read,
                    match_resource([&service](std::int64_t id) { return service.robots(id); })});
  routes.push_back(
      {http::verb::post, "/api/v1/matches/{id}/robots/{robot}/kill", Access::Write,
       on_match_part(robot_id, [&service](std::int64_t id, const store::RobotId& robot,
                                          const net::RouteContext&) {
         return render(service.kill_robot(id, robot), http::status::accepted);
       })});
  routes.push_back(
      {http::verb::post, "/api/v1/matches/{id}/robots/{robot}/restart", Access::Write,
       on_match_part(robot_id, [&service](std::int64_t id, const store::RobotId& robot,
                                          const net::RouteContext&) {
         return render(service.restart_robot(id, robot), http::status::accepted);
       })});
  routes.push_back(
      {http::verb::get, "/api/v1/matches/{id}/robots/{robot}/log", Access::Read,
       on_match_part(robot_id, [&service](std::int64_t id, const store::RobotId& robot,
                                          const net::RouteContext& context) {
         auto tail = parse_log_tail(query(context));
         if (!tail) {
           return error_response(tail.error());
         }
         auto log = service.robot_log(id, robot, *tail);
         if (!log) {
           return error_response(log.error());
         }
         return net::text_response(http::status::ok, std::move(*log), "text/plain; charset=utf-8");
       })});
  return routes;
}

}  // namespace hamr::server::api::handlers
