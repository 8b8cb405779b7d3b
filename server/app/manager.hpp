#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <chrono>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/steady_timer.hpp>
#include <functional>
#include <boost/asio/io_context.hpp>
#include <tl/expected.hpp>

#include "server/api/match_service.hpp"
#include "server/app/match_recorder.hpp"
#include "server/experiment/experiments.hpp"
#include "server/match/match_registry.hpp"
#include "server/net/event_hub.hpp"
#include "server/store/queries.hpp"
#include "server/store/telemetry_writer.hpp"
#include "server/supervisor/port_pool.hpp"

namespace hamr::server::app {

// Where the manager keeps its data and finds its programs.
struct ManagerOptions {
  std::string db_path = "hamr.db";  // a file or ":memory:"
  // Match files go to <data_dir>/matches/<id>/.
  std::filesystem::path data_dir = "hamr-data";
  std::filesystem::path sim_path;
  std::filesystem::path agent_path;
  // The loopback preload library for rcssserver (RunnerOptions::loopback_bind).
  std::filesystem::path loopback_bind;
  std::uint16_t port_base = 6000;
  int port_blocks = 32;
  // Threads running the match runners' I/O.
  std::size_t threads = 2;
  store::WriterOptions writer;
  // Retention, applied when the manager opens and then once a day: keep
  // only the newest N matches that are over, and/or only those that ended
  // in the last D days (store::Queries::matches_past_retention). Unset:
  // matches are kept until deleted.
  std::optional<int> keep_matches;
  std::optional<int> keep_days;
  // The named teams of --teams FILE, for match requests and experiment arms.
  api::TeamCatalog teams;
  // The wall clock retention reads (tests pass their own).
  std::function<std::chrono::system_clock::time_point()> clock = [] {
    return std::chrono::system_clock::now();
  };
};

// The manager itself: the one place where the store (single TelemetryWriter,
// read Queries), the match runners (MatchRegistry, PortPool, an io_context
// with its own threads) and the stream (the EventHub it borrows) meet. Each
// match gets a MatchRecorder as its runner's observer. Implements the API's
// MatchService: reads come from the store, with the live state of a running
// match (status, cycle, score, robot processes) laid over them.
//
// open() migrates the database and marks matches a previous manager left
// running as aborted. shutdown() stops every match, waits for their
// processes, flushes the writer and stops the threads; the destructor does
// it too. Thread-safe: the MatchService calls may come from any thread.
class Manager : public api::MatchService, public experiment::GameHost {
 public:
  [[nodiscard]] static tl::expected<std::unique_ptr<Manager>, std::string> open(
      ManagerOptions options, net::EventHub& hub);

  Manager(ManagerOptions options, net::EventHub& hub,
          std::unique_ptr<store::TelemetryWriter> writer, std::unique_ptr<store::Queries> queries,
          int aborted_at_start);
  Manager(const Manager&) = delete;
  Manager& operator=(const Manager&) = delete;
  ~Manager() override;

  // The first step of shutdown(), while the HTTP server still answers: no
  // experiment starts or records a game any more, and every match is
  // stopped and waited for (at most `timeout`). A shutdown that let the HTTP
  // sessions wind down first gave a running game the seconds to finish and
  // the next one the time to start. Idempotent.
  void stop_games(std::chrono::milliseconds timeout = std::chrono::seconds(15));
  // stop_games(), then commits everything queued and stops the threads.
  // Idempotent.
  void shutdown(std::chrono::milliseconds timeout = std::chrono::seconds(15));

  // How many matches a previous manager left running that open() aborted.
  [[nodiscard]] int aborted_at_start() const { return aborted_at_start_; }

  [[nodiscard]] std::uint32_t choose_seed() override;
  [[nodiscard]] const api::TeamCatalog& teams() const override { return options_.teams; }
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> create_match(
      const match::MatchConfig& config) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> list_matches(
      const api::MatchListQuery& query) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> match(std::int64_t id) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> stop_match(std::int64_t id) override;
  [[nodiscard]] tl::expected<std::int64_t, api::ApiError> matches_running() override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> robots(std::int64_t match) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> kill_robot(
      std::int64_t match, const store::RobotId& robot) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> restart_robot(
      std::int64_t match, const store::RobotId& robot) override;
  [[nodiscard]] tl::expected<std::string, api::ApiError> robot_log(std::int64_t match,
                                                                   const store::RobotId& robot,
                                                                   int tail) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> create_task(
      std::int64_t match, const api::TaskRequest& task) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> tasks(
      std::int64_t match, const api::TaskListQuery& query) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> task(std::int64_t match,
                                                                 int task) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> cancel_task(std::int64_t match,
                                                                        int task) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> history(
      std::int64_t match, store::HistoryKind kind, const api::HistoryQuery& query) override;
  [[nodiscard]] tl::expected<std::string, api::ApiError> history_csv(
      std::int64_t match, store::HistoryKind kind, const api::HistoryQuery& query) override;
  [[nodiscard]] tl::expected<store::HistoryCsvChunk, api::ApiError> history_csv_chunk(
      std::int64_t match, store::HistoryKind kind, const store::HistoryFilter& filter,
      std::optional<store::HistoryCursor> after, std::int64_t offset, int rows) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> summary(std::int64_t match) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> message_counts(std::int64_t match,
                                                                           int from,
                                                                           int to) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> message_series(
      std::int64_t match, int width, const std::string& direction) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> utility_series(std::int64_t match,
                                                                           int width) override;
  [[nodiscard]] tl::expected<api::GameLogFile, api::ApiError> game_log(
      std::int64_t match, api::GameLogKind kind) override;
  [[nodiscard]] tl::expected<net::Subscription, api::ApiError> subscribe(
      std::optional<std::int64_t> match) override;
  [[nodiscard]] tl::expected<void, api::ApiError> delete_match(std::int64_t match) override;

  // Deletes the matches the retention options let go as of `now`; the ids
  // deleted (a match that could not be deleted is logged and kept).
  std::vector<std::int64_t> apply_retention(std::chrono::system_clock::time_point now);
  [[nodiscard]] api::ExperimentService& experiments() override { return *experiments_; }
  // The same as the runner itself (hamr-manager run-shard plays a shard's
  // games with it).
  [[nodiscard]] experiment::Experiments& experiment_runner() { return *experiments_; }

  // experiment::GameHost: an experiment's game is a match like any other.
  [[nodiscard]] tl::expected<std::int64_t, std::string> start_game(
      const match::MatchConfig& config, experiment::GameHost::Ended ended,
      experiment::CycleWatch watch) override;
  [[nodiscard]] tl::expected<void, std::string> inject_task(std::int64_t match, rcss::Side side,
                                                            const nlohmann::json& body) override;
  [[nodiscard]] tl::expected<void, std::string> kill_robot(std::int64_t match, rcss::Side side,
                                                           int unum) override;
  void release_game(std::int64_t match, int cycle) override;
  void stop_game(std::int64_t match) override;
  [[nodiscard]] std::optional<nlohmann::json> game_summary(std::int64_t match) override;

 private:
  // The live runner of `id`, or the error for a match that is not running
  // (match.not_found when there is no such match at all).
  [[nodiscard]] tl::expected<std::shared_ptr<match::MatchRunner>, api::ApiError> live_runner(
      std::int64_t id);
  // The robot object from the store with the runner's live process state.
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> robot_json(
      std::int64_t match, const store::RobotId& robot);
  void overlay_match(nlohmann::json& match) const;
  // Sets each match object's "experiment": the game it is the latest match
  // of ({"id", "arm", "game"}), or null.
  void link_experiments(std::vector<nlohmann::json*> matches) const;
  // Runs apply_retention once a day on the io threads.
  void schedule_retention();
  // create_match, telling `ended` (if any) the final MatchInfo once stored.
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> start_match(
      const match::MatchConfig& config, MatchRecorder::Ended ended,
      experiment::CycleWatch watch = {});

  // Declaration order is destruction order in reverse: the runners (in the
  // registry) go first, while the io_context, the port pool and the writer
  // their observers use are still there.
  ManagerOptions options_;
  net::EventHub& hub_;
  std::unique_ptr<store::TelemetryWriter> writer_;
  std::unique_ptr<store::Queries> queries_;
  supervisor::PortPool ports_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  boost::asio::steady_timer retention_timer_;
  match::MatchRegistry registry_;
  int aborted_at_start_ = 0;

  std::mutex seed_mutex_;
  std::mt19937 seed_rng_;

  std::vector<std::thread> threads_;
  std::once_flag stop_games_once_;
  std::once_flag shutdown_once_;
  // Destroyed first: its runners use everything above.
  std::unique_ptr<experiment::Experiments> experiments_;
};

}  // namespace hamr::server::app
