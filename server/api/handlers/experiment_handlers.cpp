#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <string>
#include <utility>

#include "server/api/experiment_service.hpp"
#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/experiment/report_html.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

namespace {

// A non-negative integer of [low, high] in `text`, else nullopt.
std::optional<std::int64_t> integer_in(std::string_view text, std::int64_t low,
                                       std::int64_t high) {
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < low ||
      value > high) {
    return std::nullopt;
  }
  return value;
}

// GET /experiments paging: limit 1..1000 (100), offset >= 0 (0); any other
// parameter but `token` is refused, every problem at once.
tl::expected<store::Page, ApiError> parse_page(const QueryParams& params) {
  std::vector<FieldError> errors;
  store::Page page;
  for (const auto& [key, value] : params) {
    if (key == "limit") {
      if (auto limit = integer_in(value, 1, 1000)) {
        page.limit = static_cast<int>(*limit);
      } else {
        errors.push_back({"limit", "must be an integer in 1..1000"});
      }
    } else if (key == "offset") {
      if (auto offset = integer_in(value, 0, std::numeric_limits<int>::max())) {
        page.offset = *offset;
      } else {
        errors.push_back({"offset", fmt::format("must be an integer in 0..{}",
                                                std::numeric_limits<int>::max())});
      }
    } else if (key != "token") {
      errors.push_back({key, "unknown query parameter"});
    }
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return page;
}

// Answers 404 experiment.not_found for a bad {id} or any query parameter
// (400), else act(id).
template <typename Act>
net::RouteHandler on_experiment(Act act) {
  return [act](const net::RouteContext& context) -> net::Response {
    const auto text = context.param("id");
    const auto id = integer_in(text, 1, std::numeric_limits<std::int64_t>::max());
    if (!id) {
      return error_response(
          ApiError::not_found("experiment.not_found", fmt::format("no experiment {}", text)));
    }
    if (auto none = parse_no_query(query(context)); !none) {
      return error_response(none.error());
    }
    return act(*id);
  };
}

}  // namespace

std::vector<Route> experiment_routes(ExperimentService& service) {
  std::vector<Route> routes;
  routes.push_back({http::verb::post, "/api/v1/experiments", Access::Write,
                    [&service](const net::RouteContext& context) {
                      auto body = json_body(context);
                      if (!body) {
                        return error_response(body.error());
                      }
                      return render(service.create_experiment(*body), http::status::created);
                    }});
  // Bundles travel as paths on the manager's machine (docs/bundles.md): a
  // shard's database holds whole games' histories, far beyond a body limit.
  routes.push_back({http::verb::post, "/api/v1/experiments/import", Access::Write,
                    [&service](const net::RouteContext& context) {
                      auto body = json_body(context);
                      if (!body) {
                        return error_response(body.error());
                      }
                      return render(service.import_bundles(*body), http::status::ok);
                    }});
  routes.push_back({http::verb::get, "/api/v1/experiments", Access::Read,
                    [&service](const net::RouteContext& context) {
                      auto page = parse_page(query(context));
                      if (!page) {
                        return error_response(page.error());
                      }
                      return render(service.list_experiments(*page), http::status::ok);
                    }});
  routes.push_back({http::verb::get, "/api/v1/experiment-plans", Access::Read,
                    [&service](const net::RouteContext& context) {
                      if (auto none = parse_no_query(query(context)); !none) {
                        return error_response(none.error());
                      }
                      return render(service.plans(), http::status::ok);
                    }});
  routes.push_back({http::verb::get, "/api/v1/experiments/{id}", Access::Read,
                    on_experiment([&service](std::int64_t id) {
                      return render(service.experiment(id), http::status::ok);
                    })});
  routes.push_back({http::verb::post, "/api/v1/experiments/{id}/stop", Access::Write,
                    on_experiment([&service](std::int64_t id) {
                      return render(service.stop_experiment(id), http::status::accepted);
                    })});
  routes.push_back({http::verb::get, "/api/v1/experiments/{id}/report", Access::Read,
                    on_experiment([&service](std::int64_t id) {
                      return render(service.experiment_report(id), http::status::ok);
                    })});
  routes.push_back({http::verb::get, "/api/v1/experiments/{id}/report.html", Access::Read,
                    on_experiment([&service](std::int64_t id) -> net::Response {
                      auto report = service.experiment_report(id);
                      if (!report) {
                        return error_response(report.error());
                      }
                      return net::text_response(http::status::ok,
                                                hamr::server::experiment::report_html(*report),
                                                "text/html; charset=utf-8");
                    })});
  routes.push_back({http::verb::get, "/api/v1/experiments/{id}/report.csv", Access::Read,
                    on_experiment([&service](std::int64_t id) -> net::Response {
                      auto csv = service.experiment_report_csv(id);
                      if (!csv) {
                        return error_response(csv.error());
                      }
                      return net::text_response(http::status::ok, std::move(*csv),
                                                "text/csv; charset=utf-8");
                    })});
  return routes;
}

}  // namespace hamr::server::api::handlers
