#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/api/experiment_service.hpp"
#include "server/api/list_query.hpp"
#include "server/api/task_request.hpp"
#include "server/api/team_catalog.hpp"
#include "server/match/match_config.hpp"
#include "server/net/handler.hpp"
#include "server/store/queries.hpp"
#include "server/store/robot_id.hpp"

namespace hamr::server::api {

// The game logs a simulator writes into a match's folder: the RCG (what
// log players replay) and the RCL (messages and commands, when written).
enum class GameLogKind { Rcg, Rcl };

// A stored game log: its file, and whether it is complete (the simulator
// renamed it at the end) or still being written (incomplete.rcg).
struct GameLogFile {
  std::filesystem::path path;
  bool complete = true;
};

// What the API's handlers ask of the manager, in the contract's terms:
// inputs are validated values, results are the JSON objects of the contract
// or the ApiError to answer with. The handlers own parsing, auth and
// rendering; an implementation (app::Manager) owns the matches and the store.
// Implementations must be safe to call from several HTTP threads at once.
class MatchService {
 public:
  virtual ~MatchService() = default;

  // A seed for a match whose body names none.
  [[nodiscard]] virtual std::uint32_t choose_seed() = 0;
  // The named teams a match request may name ({"team": NAME}): the
  // manager's teams file; none by default.
  [[nodiscard]] virtual const TeamCatalog& teams() const { return TeamCatalog::none(); }
  // Records and starts a match; the match object (status starting), or
  // server.busy when no port block is free.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> create_match(
      const match::MatchConfig& config) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> list_matches(
      const MatchListQuery& query) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> match(std::int64_t id) = 0;
  // Asks a running match to stop; the match object. match.not_running once over.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> stop_match(std::int64_t id) = 0;
  // How many matches are starting or running.
  [[nodiscard]] virtual tl::expected<std::int64_t, ApiError> matches_running() = 0;

  // {"items":[robot...]}.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> robots(std::int64_t match) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> kill_robot(
      std::int64_t match, const store::RobotId& robot) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> restart_robot(
      std::int64_t match, const store::RobotId& robot) = 0;
  // The last `tail` lines of the robot's stderr log.
  [[nodiscard]] virtual tl::expected<std::string, ApiError> robot_log(
      std::int64_t match, const store::RobotId& robot, int tail) = 0;

  // Stores the task, picks its id and hands it to the side's live robots.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> create_task(
      std::int64_t match, const TaskRequest& task) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> tasks(
      std::int64_t match, const TaskListQuery& query) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> task(std::int64_t match,
                                                                    int task) = 0;
  // Records the cancellation and sends cancel_task to the side's live robots.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> cancel_task(std::int64_t match,
                                                                           int task) = 0;

  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> history(
      std::int64_t match, store::HistoryKind kind, const HistoryQuery& query) = 0;
  [[nodiscard]] virtual tl::expected<std::string, ApiError> history_csv(
      std::int64_t match, store::HistoryKind kind, const HistoryQuery& query) = 0;
  // One piece of a whole CSV export (store::Queries::history_csv_chunk).
  [[nodiscard]] virtual tl::expected<store::HistoryCsvChunk, ApiError> history_csv_chunk(
      std::int64_t match, store::HistoryKind kind, const store::HistoryFilter& filter,
      std::optional<store::HistoryCursor> after, std::int64_t offset, int rows) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> summary(std::int64_t match) = 0;
  // Messages per side and layer in cycles from..to (store::Queries::message_counts).
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> message_counts(std::int64_t match,
                                                                              int from, int to) = 0;
  // The match's messages of `direction` per bin of `width` cycles, side
  // and layer (store::Queries::message_series).
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> message_series(
      std::int64_t match, int width, const std::string& direction) = 0;
  // Each robot's best utility per bin of `width` cycles
  // (store::Queries::utility_series).
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> utility_series(std::int64_t match,
                                                                              int width) = 0;
  // The match's game log of `kind` in its folder: match.not_found, or
  // log.not_found when the folder holds none (logging off, an external
  // server, a match that failed before its server started).
  [[nodiscard]] virtual tl::expected<GameLogFile, ApiError> game_log(std::int64_t match,
                                                                     GameLogKind kind) = 0;
  // Deletes a match that is over: its rows in every table and its folder.
  // match.not_found; match.running while it is starting or running.
  [[nodiscard]] virtual tl::expected<void, ApiError> delete_match(std::int64_t match) = 0;

  // The experiments (docs/experiments.md); lives as long as the service.
  [[nodiscard]] virtual ExperimentService& experiments() = 0;

  // What a WebSocket client of `match` (every match's status when empty)
  // subscribes to, with a status snapshot first. match.not_found.
  [[nodiscard]] virtual tl::expected<net::Subscription, ApiError> subscribe(
      std::optional<std::int64_t> match) = 0;
};

}  // namespace hamr::server::api
