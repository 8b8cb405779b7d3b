#include <string>
#include <utility>

#include "server/api/handlers/handlers.hpp"
#include "server/api/history_csv_source.hpp"
#include "server/api/handlers/match_route.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

namespace {

net::RouteHandler history_handler(MatchService& service, store::HistoryKind kind) {
  return on_match([&service, kind](std::int64_t id, const net::RouteContext& context) {
    auto history = parse_history_query(query(context), kind);
    if (!history) {
      return error_response(history.error());
    }
    if (history->whole) {
      auto source = HistoryCsvSource::start(service, id, kind, history->filter,
                                            history->page.offset);
      if (!source) {
        return error_response(source.error());
      }
      return net::stream_response(http::status::ok, std::move(*source), "text/csv; charset=utf-8");
    }
    if (history->csv) {
      auto csv = service.history_csv(id, kind, *history);
      if (!csv) {
        return error_response(csv.error());
      }
      return net::text_response(http::status::ok, std::move(*csv), "text/csv; charset=utf-8");
    }
    return render(service.history(id, kind, *history), http::status::ok);
  });
}

// A binned series of a match (message-series, utility-series): its query
// checked, its width resolved against the match's cycle as GET
// /matches/{id} reports it, then read(id, width, series) answered.
template <typename Read>
net::RouteHandler series_handler(MatchService& service, store::HistoryKind kind, Read read) {
  return on_match([&service, kind, read](std::int64_t id, const net::RouteContext& context) {
    auto series = parse_series_query(query(context), kind);
    if (!series) {
      return error_response(series.error());
    }
    auto match = service.match(id);
    if (!match) {
      return error_response(match.error());
    }
    auto width = series_width(*series, match->value("cycle", 0));
    if (!width) {
      return error_response(width.error());
    }
    return render(read(id, *width, *series), http::status::ok);
  });
}

}  // namespace

std::vector<Route> history_routes(MatchService& service) {
  const std::pair<const char*, store::HistoryKind> kinds[] = {
      {"events", store::HistoryKind::Events},     {"utilities", store::HistoryKind::Utilities},
      {"bids", store::HistoryKind::Bids},         {"awards", store::HistoryKind::Awards},
      {"messages", store::HistoryKind::Messages},
  };
  std::vector<Route> routes;
  for (const auto& [name, kind] : kinds) {
    routes.push_back({http::verb::get, std::string("/api/v1/matches/{id}/") + name, Access::Read,
                      history_handler(service, kind)});
  }
  routes.push_back({http::verb::get, "/api/v1/matches/{id}/summary", Access::Read,
                    match_resource([&service](std::int64_t id) { return service.summary(id); })});
  routes.push_back(
      {http::verb::get, "/api/v1/matches/{id}/message-counts", Access::Read,
       on_match([&service](std::int64_t id, const net::RouteContext& context) {
         auto window = parse_cycle_window(query(context));
         if (!window) {
           return error_response(window.error());
         }
         return render(service.message_counts(id, window->from, window->to), http::status::ok);
       })});
  routes.push_back(
      {http::verb::get, "/api/v1/matches/{id}/message-series", Access::Read,
       series_handler(service, store::HistoryKind::Messages,
                      [&service](std::int64_t id, int width, const SeriesQuery& series) {
                        return service.message_series(id, width, series.direction);
                      })});
  routes.push_back(
      {http::verb::get, "/api/v1/matches/{id}/utility-series", Access::Read,
       series_handler(service, store::HistoryKind::Utilities,
                      [&service](std::int64_t id, int width, const SeriesQuery&) {
                        return service.utility_series(id, width);
                      })});
  return routes;
}

}  // namespace hamr::server::api::handlers
