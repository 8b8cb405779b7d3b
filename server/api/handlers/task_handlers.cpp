#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/match_route.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/api/task_request.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

std::vector<Route> task_routes(MatchService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::post, "/api/v1/matches/{id}/tasks", Access::Write,
                    on_match([&service](std::int64_t id, const net::RouteContext& context) {
                      auto body = json_body(context);
                      if (!body) {
                        return error_response(body.error());
                      }
                      auto task = parse_task_request(*body);
                      if (!task) {
                        return error_response(task.error());
                      }
                      return render(service.create_task(id, *task), http::status::created);
                    })});
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/tasks", Access::Read,
                    on_match([&service](std::int64_t id, const net::RouteContext& context) {
                      auto list = parse_task_list_query(query(context));
                      if (!list) {
                        return error_response(list.error());
                      }
                      return render(service.tasks(id, *list), http::status::ok);
                    })});
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/tasks/{task}", Access::Read,
                    on_match_part(task_id, [&service](std::int64_t id, int task,
                                                      const net::RouteContext&) {
                      return render(service.task(id, task), http::status::ok);
                    })});
  routes.push_back({http::verb::delete_, "/api/v1/matches/{id}/tasks/{task}", Access::Write,
                    on_match_part(task_id, [&service](std::int64_t id, int task,
                                                      const net::RouteContext&) {
                      return render(service.cancel_task(id, task), http::status::accepted);
                    })});
  return routes;
}

}  // namespace hamr::server::api::handlers
