#include "server/api/list_query.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <limits>
#include <vector>

#include "agent/architecture_names.hpp"
#include "server/match/match_config.hpp"
#include "server/store/robot_id.hpp"

namespace hamr::server::api {
namespace {

// Collects the problems of one query string.
class QueryReader {
 public:
  explicit QueryReader(const QueryParams& params) : params_(params) {}

  std::optional<std::string> text(std::string_view name) const {
    const auto found = params_.find(name);
    if (found == params_.end()) {
      return std::nullopt;
    }
    return found->second;
  }

  std::optional<int> integer(std::string_view name, long long low, long long high) {
    const auto value = text(name);
    if (!value) {
      return std::nullopt;
    }
    long long number = 0;
    const auto [end, error] = std::from_chars(value->data(), value->data() + value->size(), number);
    if (value->empty() || error != std::errc() || end != value->data() + value->size() ||
        number < low || number > high) {
      fail(name, fmt::format("must be an integer in {}..{}", low, high));
      return std::nullopt;
    }
    return static_cast<int>(number);
  }

  std::optional<std::string> one_of(std::string_view name,
                                    std::initializer_list<std::string_view> allowed) {
    auto value = text(name);
    if (value && std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
      std::string list;
      for (const auto item : allowed) {
        list += list.empty() ? "" : ", ";
        list += item;
      }
      fail(name, fmt::format("must be one of {}", list));
      return std::nullopt;
    }
    return value;
  }

  // One of the architectures of agent/architecture_names.hpp, or an
  // external team's match::kCommandStack.
  std::optional<std::string> architecture(std::string_view name) {
    auto value = text(name);
    if (value && !architectures::index_of(*value) && *value != match::kCommandStack) {
      fail(name, fmt::format("must be one of {} or {} (an external team)",
                             architectures::joined_names(), match::kCommandStack));
      return std::nullopt;
    }
    return value;
  }

  store::Page page() {
    store::Page page;
    if (auto limit = integer("limit", 1, 1000)) {
      page.limit = *limit;
    }
    if (auto offset = integer("offset", 0, std::numeric_limits<int>::max())) {
      page.offset = *offset;
    }
    return page;
  }

  void fail(std::string_view name, std::string message) {
    errors_.push_back({std::string(name), std::move(message)});
  }

  void reject_unknown(std::initializer_list<std::string_view> known) {
    for (const auto& [key, value] : params_) {
      if (key != "token" && std::find(known.begin(), known.end(), key) == known.end()) {
        fail(key, "unknown query parameter");
      }
    }
  }

  template <typename T>
  tl::expected<T, ApiError> finish(T value) {
    if (!errors_.empty()) {
      return tl::make_unexpected(ApiError::invalid(std::move(errors_)));
    }
    return value;
  }

  tl::expected<void, ApiError> finish() {
    if (!errors_.empty()) {
      return tl::make_unexpected(ApiError::invalid(std::move(errors_)));
    }
    return {};
  }

 private:
  const QueryParams& params_;
  std::vector<FieldError> errors_;
};

}  // namespace

QueryParams make_query_params(const std::vector<std::pair<std::string, std::string>>& query) {
  QueryParams params;
  for (const auto& [key, value] : query) {
    params.emplace(key, value);
  }
  return params;
}

tl::expected<MatchListQuery, ApiError> parse_match_list_query(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({"limit", "offset", "status", "team", "architecture"});
  MatchListQuery query;
  query.page = reader.page();
  query.filter.status = reader.one_of(
      "status", {"starting", "running", "finished", "failed", "aborted", "stopped"});
  query.filter.team = reader.text("team");
  query.filter.architecture = reader.architecture("architecture");
  return reader.finish(std::move(query));
}

tl::expected<TaskListQuery, ApiError> parse_task_list_query(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({"limit", "offset", "side", "status"});
  TaskListQuery query;
  query.page = reader.page();
  query.filter.side = reader.one_of("side", {"left", "right"});
  query.filter.status = reader.one_of("status", {"queued", "bidding", "awarded", "underway",
                                                 "completed", "failed", "expired", "cancelled"});
  return reader.finish(std::move(query));
}

tl::expected<HistoryQuery, ApiError> parse_history_query(const QueryParams& params,
                                                         store::HistoryKind kind) {
  QueryReader reader(params);
  const bool messages = kind == store::HistoryKind::Messages;
  if (messages) {
    reader.reject_unknown({"limit", "offset", "robot", "from", "to", "kind", "direction", "format"});
  } else {
    reader.reject_unknown({"limit", "offset", "robot", "from", "to", "kind", "format"});
  }
  HistoryQuery query;
  query.page = reader.page();
  if (auto robot = reader.text("robot")) {
    if (store::RobotId::parse(*robot)) {
      query.filter.robot = *robot;
    } else {
      reader.fail("robot", "must be left-N or right-N with N in 1..11");
    }
  }
  constexpr int kMaxCycle = std::numeric_limits<int>::max();
  query.filter.from = reader.integer("from", 0, kMaxCycle);
  query.filter.to = reader.integer("to", 0, kMaxCycle);
  if (query.filter.from && query.filter.to && *query.filter.from > *query.filter.to) {
    reader.fail("to", "must not be less than from");
  }
  if (auto what = reader.text("kind")) {
    if (what->empty()) {
      reader.fail("kind", "must not be empty");
    } else {
      query.filter.kind = *what;
    }
  }
  if (messages) {
    query.filter.direction = reader.one_of("direction", {"sent", "heard", "blocked"});
  }
  if (auto format = reader.one_of("format", {"json", "csv"})) {
    query.csv = *format == "csv";
  }
  query.whole = query.csv && !reader.text("limit");
  return reader.finish(std::move(query));
}

tl::expected<FramesQuery, ApiError> parse_frames_query(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({"from", "to", "step"});
  FramesQuery query;
  query.step = reader.integer("step", 1, kMaxFrameStep).value_or(1);
  const int page_cycles = kMaxFramesPerPage * query.step;
  const int max_cycle = std::numeric_limits<int>::max() - page_cycles;
  query.from = reader.integer("from", 0, max_cycle).value_or(0);
  query.to = query.from + 300 * query.step - 1;
  if (reader.text("to")) {
    if (auto to = reader.integer("to", query.from, query.from + page_cycles - 1)) {
      query.to = *to;
    }
  }
  return reader.finish(query);
}

tl::expected<CycleWindow, ApiError> parse_cycle_window(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({"from", "to"});
  CycleWindow window;
  window.from = reader.integer("from", 0, std::numeric_limits<int>::max() - kMaxCountCycles)
                    .value_or(0);
  window.to = window.from + kMaxCountCycles - 1;
  if (reader.text("to")) {
    if (auto to = reader.integer("to", window.from, window.from + kMaxCountCycles - 1)) {
      window.to = *to;
    }
  }
  return reader.finish(window);
}

tl::expected<SeriesQuery, ApiError> parse_series_query(const QueryParams& params,
                                                       store::HistoryKind kind) {
  QueryReader reader(params);
  const bool messages = kind == store::HistoryKind::Messages;
  if (messages) {
    reader.reject_unknown({"width", "direction"});
  } else {
    reader.reject_unknown({"width"});
  }
  SeriesQuery query;
  query.width = reader.integer("width", 1, std::numeric_limits<int>::max());
  if (messages) {
    query.direction =
        reader.one_of("direction", {"sent", "heard", "blocked"}).value_or(query.direction);
  }
  return reader.finish(std::move(query));
}

tl::expected<int, ApiError> series_width(const SeriesQuery& query, int cycle) {
  if (!query.width) {
    return cycle / kDefaultSeriesBins + 1;
  }
  // Cycles 0..cycle make cycle / width + 1 bins.
  const int narrowest = cycle / kMaxSeriesBins + 1;
  if (*query.width < narrowest) {
    return tl::make_unexpected(ApiError::invalid(
        {{"width", fmt::format("must be at least {}: at most {} bins of cycles 0..{}", narrowest,
                               kMaxSeriesBins, cycle)}}));
  }
  return *query.width;
}

tl::expected<int, ApiError> parse_log_tail(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({"tail"});
  const int tail = reader.integer("tail", 1, 10000).value_or(200);
  return reader.finish(tail);
}

tl::expected<void, ApiError> parse_no_query(const QueryParams& params) {
  QueryReader reader(params);
  reader.reject_unknown({});
  return reader.finish();
}

}  // namespace hamr::server::api
