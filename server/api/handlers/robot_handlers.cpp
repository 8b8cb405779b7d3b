#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

namespace {

// A POST on one robot: the match id and robot id from the path, then `act`.
template <typename Act>
net::RouteHandler robot_action(MatchService& service, Act act) {
  return [&service, act](const net::RouteContext& context) {
    auto id = match_id(context);
    if (!id) {
      return error_response(id.error());
    }
    auto robot = robot_id(context);
    if (!robot) {
      return error_response(robot.error());
    }
    return render(act(service, *id, *robot), http::status::accepted);
  };
}

}  // namespace

std::vector<Route> robot_routes(MatchService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/robots", Access::Read,
                    [&service](const net::RouteContext& context) {
                      auto id = match_id(context);
                      if (!id) {
                        return error_response(id.error());
                      }
                      if (auto none = parse_no_query(query(context)); !none) {
                        return error_response(none.error());
                      }
                      return render(service.robots(*id), http::status::ok);
                    }});
  routes.push_back({http::verb::post, "/api/v1/matches/{id}/robots/{robot}/kill", Access::Write,
                    robot_action(service, [](MatchService& s, std::int64_t id,
                                             const store::RobotId& robot) {
                      return s.kill_robot(id, robot);
                    })});
  routes.push_back({http::verb::post, "/api/v1/matches/{id}/robots/{robot}/restart",
                    Access::Write,
                    robot_action(service, [](MatchService& s, std::int64_t id,
                                             const store::RobotId& robot) {
                      return s.restart_robot(id, robot);
                    })});
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/robots/{robot}/log", Access::Read,
                    [&service](const net::RouteContext& context) {
                      auto id = match_id(context);
                      if (!id) {
                        return error_response(id.error());
                      }
                      auto robot = robot_id(context);
                      if (!robot) {
                        return error_response(robot.error());
                      }
                      auto tail = parse_log_tail(query(context));
                      if (!tail) {
                        return error_response(tail.error());
                      }
                      auto log = service.robot_log(*id, *robot, *tail);
                      if (!log) {
                        return error_response(log.error());
                      }
                      return net::text_response(http::status::ok, std::move(*log),
                                                "text/plain; charset=utf-8");
                    }});
  return routes;
}

}  // namespace hamr::server::api::handlers
