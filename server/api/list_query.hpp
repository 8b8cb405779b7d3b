#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/store/queries.hpp"

namespace hamr::server::api {

// Query parameters of a request target, already percent-decoded.
using QueryParams = std::map<std::string, std::string, std::less<>>;

// The parameters of a parsed target's query (net::Target::query); a repeated
// name keeps its first value, as net::Target::query_value reads it.
[[nodiscard]] QueryParams make_query_params(
    const std::vector<std::pair<std::string, std::string>>& query);

// GET /matches: paging (limit 1..1000, default 100; offset >= 0, default 0),
// status, team, architecture.
struct MatchListQuery {
  store::Page page;
  store::MatchFilter filter;
};

// GET /matches/{id}/tasks: paging, side, status.
struct TaskListQuery {
  store::Page page;
  store::TaskFilter filter;
};

// GET /matches/{id}/{events,utilities,bids,awards,messages}: paging, robot
// (left-N/right-N), cycle range from..to (inclusive, from <= to), kind,
// direction (messages only) and format (json or csv).
// With format=csv and no limit the answer is the whole filtered list (after
// `offset` rows), streamed: `whole`.
struct HistoryQuery {
  store::Page page;
  store::HistoryFilter filter;
  bool csv = false;
  bool whole = false;
};

// Each parser checks every parameter it knows and refuses unknown ones
// ("token", the WebSocket credential, is always allowed); all problems are
// details of one 400 request.invalid error.
[[nodiscard]] tl::expected<MatchListQuery, ApiError> parse_match_list_query(
    const QueryParams& params);
[[nodiscard]] tl::expected<TaskListQuery, ApiError> parse_task_list_query(
    const QueryParams& params);
[[nodiscard]] tl::expected<HistoryQuery, ApiError> parse_history_query(const QueryParams& params,
                                                                       store::HistoryKind kind);
// GET /matches/{id}/frames: cycles from..to (inclusive), one frame every
// `step` cycles (1..kMaxFrameStep, default 1); from >= 0 (default 0), to >=
// from (default from + 300 * step - 1) and at most kMaxFramesPerPage frames
// (to - from < kMaxFramesPerPage * step).
inline constexpr int kMaxFramesPerPage = 1000;
inline constexpr int kMaxFrameStep = 1000;
struct FramesQuery {
  int from = 0;
  int to = 299;
  int step = 1;
};
[[nodiscard]] tl::expected<FramesQuery, ApiError> parse_frames_query(const QueryParams& params);
// GET /matches/{id}/message-counts: cycles from..to (inclusive); from >= 0
// (default 0), to >= from (default from + kMaxCountCycles - 1) and at most
// kMaxCountCycles cycles, so one answer scans a bounded part of the messages.
inline constexpr int kMaxCountCycles = 1000;
struct CycleWindow {
  int from = 0;
  int to = kMaxCountCycles - 1;
};
[[nodiscard]] tl::expected<CycleWindow, ApiError> parse_cycle_window(const QueryParams& params);
// GET /matches/{id}/message-series and /utility-series: bins of `width`
// cycles (a row at cycle c is in bin c / width), of messages of one
// `direction` (sent, heard or blocked, default sent; message-series only,
// kind Messages) or of utilities (kind Utilities). width is 1.. and
// optional here: series_width() gives its default and its bound, which
// depend on the match's cycle.
inline constexpr int kMaxSeriesBins = 1000;
inline constexpr int kDefaultSeriesBins = 120;
struct SeriesQuery {
  std::optional<int> width;
  std::string direction = "sent";
};
[[nodiscard]] tl::expected<SeriesQuery, ApiError> parse_series_query(const QueryParams& params,
                                                                     store::HistoryKind kind);
// The width of `query`'s bins for a match at cycle `cycle`: the one asked,
// else the width that puts cycles 0..cycle in kDefaultSeriesBins bins (the
// console's); 400 request.invalid (field width) when the asked width makes
// more than kMaxSeriesBins bins of cycles 0..cycle, so an answer stays
// bounded.
[[nodiscard]] tl::expected<int, ApiError> series_width(const SeriesQuery& query, int cycle);
// GET .../log: tail 1..10000 lines (default 200).
[[nodiscard]] tl::expected<int, ApiError> parse_log_tail(const QueryParams& params);
// A query with no parameters but the token.
[[nodiscard]] tl::expected<void, ApiError> parse_no_query(const QueryParams& params);

}  // namespace hamr::server::api
