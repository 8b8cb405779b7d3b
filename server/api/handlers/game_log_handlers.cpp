#include <fmt/format.h>

#include <string>
#include <system_error>

#include <boost/beast/http/field.hpp>

#include "server/api/handlers/handlers.hpp"
#include "server/api/handlers/match_route.hpp"
#include "server/api/handlers/request_context.hpp"
#include "server/match/rcg_replay.hpp"
#include "server/net/file_source.hpp"
#include "server/net/gzip_source.hpp"
#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {

namespace http = boost::beast::http;

namespace {

// Streams the match's stored game log: gzip-compressed on the way when the
// client accepts it, else as it is, with its length when the log is
// complete (one still being written grows, so it is sent chunked).
net::RouteHandler game_log_handler(MatchService& service, GameLogKind kind,
                                   const char* extension) {
  return on_match([&service, kind, extension](std::int64_t id,
                                             const net::RouteContext& context) -> net::Response {
    if (auto none = parse_no_query(query(context)); !none) {
      return error_response(none.error());
    }
    auto log = service.game_log(id, kind);
    if (!log) {
      return error_response(log.error());
    }
    auto file = net::FileSource::open(log->path);
    if (!file) {
      return error_response(ApiError::not_found("log.not_found", file.error()));
    }
    const bool gzip = net::accepts_gzip(context.request);
    std::optional<std::uint64_t> length;
    std::error_code error;
    if (const auto size = std::filesystem::file_size(log->path, error);
        !gzip && log->complete && !error) {
      length = size;
    }
    std::shared_ptr<net::BodySource> source = std::move(*file);
    if (gzip) {
      source = std::make_shared<net::GzipSource>(std::move(source));
    }
    auto response =
        net::stream_response(http::status::ok, std::move(source), "application/octet-stream",
                             length);
    if (gzip) {
      response.set(http::field::content_encoding, "gzip");
    }
    response.set(http::field::vary, "Accept-Encoding");
    response.set(http::field::content_disposition,
                 fmt::format("attachment; filename=\"match-{}.{}\"", id, extension));
    return response;
  });
}

// The frames of a page of cycles read from the match's stored RCG, each as
// the live stream's frame message: a replay of the match (every cycle), or
// with `step` a sample of it (the history page's stamina plot).
net::RouteHandler frames_handler(MatchService& service) {
  return on_match([&service](std::int64_t id, const net::RouteContext& context) -> net::Response {
    auto page_query = parse_frames_query(query(context));
    if (!page_query) {
      return error_response(page_query.error());
    }
    auto log = service.game_log(id, GameLogKind::Rcg);
    if (!log) {
      return error_response(log.error());
    }
    auto page = match::read_replay_frames(log->path, page_query->from, page_query->to,
                                          log->complete, page_query->step);
    if (!page) {
      return error_response(ApiError{500, "log.unreadable",
                                     fmt::format("the game log of match {} cannot be replayed: {}",
                                                 id, page.error()),
                                     {}});
    }
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& frame : page->frames) {
      frames.push_back(match::frame_to_json(frame, id));
    }
    return render(tl::expected<nlohmann::json, ApiError>(nlohmann::json{
                      {"match", id},
                      {"from", page_query->from},
                      {"to", page_query->to},
                      {"step", page_query->step},
                      {"next", page->next ? nlohmann::json(*page->next) : nlohmann::json()},
                      {"frames", std::move(frames)}}),
                  http::status::ok);
  });
}

}  // namespace

std::vector<Route> game_log_routes(MatchService& service) {
  return {{http::verb::get, "/api/v1/matches/{id}/log.rcg", Access::Read,
           game_log_handler(service, GameLogKind::Rcg, "rcg")},
          {http::verb::get, "/api/v1/matches/{id}/log.rcl", Access::Read,
           game_log_handler(service, GameLogKind::Rcl, "rcl")},
          {http::verb::get, "/api/v1/matches/{id}/frames", Access::Read, frames_handler(service)}};
}

}  // namespace hamr::server::api::handlers
