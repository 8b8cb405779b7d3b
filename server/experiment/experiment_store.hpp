#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/experiment/plan.hpp"
#include "server/store/database.hpp"
#include "server/store/store_error.hpp"

namespace hamr::server::experiment {

// The states of an experiment and of its games (schema/0003_experiments.sql).
inline constexpr const char* kExperimentNotFound = "experiment.not_found";

// How a game ended, as the runner records it: its state (finished, failed,
// stopped) and, for a finished game, the score in the studied team's view.
struct GameOutcome {
  std::string state;
  int studied_score = 0;
  int opponent_score = 0;
  int cycles = 0;
  // The match summary as the game ended (finished games).
  std::optional<nlohmann::json> summary;
};

// One game row as stored.
struct StoredGame {
  GameSpec spec;
  std::string state;
  std::optional<std::int64_t> match;
};

// The experiments' writes: each runs on the store's writer thread inside its
// batch (TelemetryWriter::call with Recorder::database()). Errors as values.
namespace writes {

// Inserts the experiment (status running), its arms and every game
// (pending, with its seed and studied side); returns its id.
[[nodiscard]] store::Result<std::int64_t> create(store::Database& db, const Plan& plan);
// The same with only `games` of the plan as rows (a shard's, shard_games):
// the runner and resume() then play those and no others.
[[nodiscard]] store::Result<std::int64_t> create(store::Database& db, const Plan& plan,
                                                 const std::vector<GameSpec>& games);
// The game's match started: running, linked, one more attempt.
[[nodiscard]] store::Result<void> game_started(store::Database& db, std::int64_t experiment,
                                               const GameSpec& game, std::int64_t match);
// The game ended with `outcome`; a "pending" outcome puts it back in line
// (its match ended for a reason that is not the game's, e.g. a shutdown).
[[nodiscard]] store::Result<void> game_ended(store::Database& db, std::int64_t experiment,
                                             const GameSpec& game, const GameOutcome& outcome);
// The experiment is over: finished, stopped or failed (with `error`). Only
// a running experiment ends: the first end recorded stays.
[[nodiscard]] store::Result<void> ended(store::Database& db, std::int64_t experiment,
                                        const std::string& status,
                                        const std::optional<std::string>& error);
// At start-up: the games left running by experiments still running (a
// previous manager died or stopped) go back to pending, to be played again
// with their seeds; those left running by an experiment already over (it
// was stopped and the manager ended before its games did) are recorded
// stopped. Returns the ids of the running experiments, oldest first.
[[nodiscard]] store::Result<std::vector<std::int64_t>> requeue_interrupted(store::Database& db);

}  // namespace writes

// The experiments' reads, as the API's JSON, on a read-only connection of
// its own (opened on the writer's uri). Thread-safe (one mutex: experiment
// reads are rare and small).
class ExperimentQueries {
 public:
  [[nodiscard]] static store::Result<std::unique_ptr<ExperimentQueries>> open(
      const std::string& uri);
  explicit ExperimentQueries(store::Database db);

  // The experiment object; with `games` its games too. kExperimentNotFound.
  [[nodiscard]] store::Result<nlohmann::json> experiment(std::int64_t id, bool games);
  // {"items", "total", "limit", "offset"}, newest first, without games.
  [[nodiscard]] store::Result<nlohmann::json> list(int limit, std::int64_t offset);
  // The stored plan document of the experiment.
  [[nodiscard]] store::Result<nlohmann::json> plan(std::int64_t id);
  // The experiment game each of `matches` is the latest match of, by match
  // id: {"id": experiment, "arm": index, "game": index}; other matches
  // (none of a game, or an attempt a later one replaced) are left out.
  [[nodiscard]] store::Result<std::map<std::int64_t, nlohmann::json>> links(
      const std::vector<std::int64_t>& matches);
  // The auction events the robots of `match` logged, per side:
  // {"left": {"bids", "awards", "reawards"}, "right": {...}} (re-awards:
  // awards that reassigned a task).
  [[nodiscard]] store::Result<nlohmann::json> auction_counts(std::int64_t match);
  // Its games in plan order (arm, then game).
  [[nodiscard]] store::Result<std::vector<StoredGame>> games(std::int64_t id);

 private:
  [[nodiscard]] store::Result<nlohmann::json> experiment_locked(std::int64_t id, bool games);

  std::mutex mutex_;
  store::Database db_;
};

// The report's CSV columns, one row per game, and a game's row (the game
// object of the experiment with its message totals per team over layers,
// task counts, kills and their re-award delays).
[[nodiscard]] const std::vector<std::string>& report_csv_columns();
[[nodiscard]] nlohmann::json report_csv_row(std::int64_t experiment, const nlohmann::json& game);

}  // namespace hamr::server::experiment
