#pragma once

#include <atomic>
#include <filesystem>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include <boost/asio/thread_pool.hpp>
#include <tl/expected.hpp>

#include "server/api/experiment_service.hpp"
#include "server/experiment/bundle_import.hpp"
#include "server/experiment/experiment_store.hpp"
#include "server/experiment/plan.hpp"
#include "server/match/match_config.hpp"
#include "server/match/match_state.hpp"
#include "server/net/event_hub.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::experiment {

// How many times the experiments' store writes are made before a failure
// counts (a batch rolled back for another producer's failure lands on the
// next try).
inline constexpr int kWriteAttempts = 3;

// How a game's match ended, as the manager's recorder saw it.
struct GameEnd {
  match::MatchStatus status = match::MatchStatus::Finished;
  int left_score = 0;
  int right_score = 0;
  int cycles = 0;
  // play_on cycles whose nearest player to the ball was of each side.
  int possession_left = 0;
  int possession_right = 0;
};

// Cycles of a running game at which the runner acts (a fault's cycle):
// `reached(i)` is called once, from any thread, when the match's frames
// first show cycle `cycles[i]` or later (ascending). A synchronous game
// waits at each such cycle until GameHost::release_game() is called for it,
// so the actions land at exactly that cycle.
struct CycleWatch {
  std::vector<int> cycles;
  std::function<void(std::size_t)> reached;
};

// Where the games run: the manager, which plays each as a normal match.
class GameHost {
 public:
  using Ended = std::function<void(const GameEnd&)>;
  virtual ~GameHost() = default;
  // Records and starts a match of `config`; its id, or why it could not
  // start (no port block free, a refused option). `ended` is called once,
  // from any thread, after the match's final status is stored.
  [[nodiscard]] virtual tl::expected<std::int64_t, std::string> start_game(
      const match::MatchConfig& config, Ended ended, CycleWatch watch) = 0;
  // Injects a task (a POST tasks body without side) into `side`'s robots.
  [[nodiscard]] virtual tl::expected<void, std::string> inject_task(std::int64_t match,
                                                                    rcss::Side side,
                                                                    const nlohmann::json& body) = 0;
  // Kills robot `unum` of `side` (it stays dead).
  [[nodiscard]] virtual tl::expected<void, std::string> kill_robot(std::int64_t match,
                                                                   rcss::Side side, int unum) = 0;
  // The actions at watched cycle `cycle` (and every earlier one) are done:
  // the game may go on past it.
  virtual void release_game(std::int64_t match, int cycle) = 0;
  // Asks a running match to stop.
  virtual void stop_game(std::int64_t match) = 0;
  // The match's summary (GET /matches/{id}/summary), nullopt when unknown.
  [[nodiscard]] virtual std::optional<nlohmann::json> game_summary(std::int64_t match) = 0;
};

class ExperimentRunner;

// The manager's experiments (docs/experiments.md): validates plans, records
// experiments and runs each with an ExperimentRunner, K games at a time,
// every game a match of the GameHost. All runner work runs on one thread of
// its own (starting a match blocks for its store write), so runners need no
// locks and never hold an I/O or writer thread. Progress goes to the
// store first and then, as `experiment` messages, to the hub's all-matches
// topic.
//
// resume() picks up the experiments a previous manager left running: their
// interrupted games go back to pending and are played again with their
// seeds. shutdown() (before the host stops its matches) makes the runners
// forget the ends that follow, so those games stay running in the store and
// are played again by the next manager. Thread-safe.
class Experiments : public api::ExperimentService {
 public:
  struct Options {
    // The default of a plan that names no `parallel`.
    int default_parallel = 1;
    // Seeds the bootstrap of every report with the experiment's seed.
    int bootstrap_resamples = 10000;
    // The named teams an arm may name (the manager's teams file); must
    // outlive the Experiments. None when null.
    const api::TeamCatalog* teams = nullptr;
    // The manager's match folders, where imported games' files go (empty:
    // not copied).
    std::filesystem::path matches_dir;
    // The database file, whose filesystem's room a new plan is weighed
    // against (disk_warnings); empty for an in-memory store.
    std::filesystem::path database;
  };

  Experiments(GameHost& host, store::TelemetryWriter& writer, net::EventHub& hub,
              std::unique_ptr<ExperimentQueries> queries, Options options);
  Experiments(const Experiments&) = delete;
  Experiments& operator=(const Experiments&) = delete;
  ~Experiments() override;

  // Resumes the experiments left running; returns how many.
  [[nodiscard]] tl::expected<int, std::string> resume();
  // Stops running work; ends reported after this are not recorded. Idempotent.
  void shutdown();

  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> create_experiment(
      const nlohmann::json& body) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> list_experiments(
      const store::Page& page) override;
  [[nodiscard]] nlohmann::json plans() const override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> experiment(std::int64_t id) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> stop_experiment(
      std::int64_t id) override;
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> experiment_report(
      std::int64_t id) override;
  [[nodiscard]] tl::expected<std::string, api::ApiError> experiment_report_csv(
      std::int64_t id) override;
  // POST /experiments/import (BundleImporter): {"experiment": the
  // experiment object without games, "created", "bundles"}.
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> import_bundles(
      const nlohmann::json& body) override;

  // Records `plan` with only `games` (a shard's, shard_games) and plays
  // them as create_experiment plays a whole plan; the experiment's id.
  // hamr-manager run-shard's entry point.
  [[nodiscard]] tl::expected<std::int64_t, api::ApiError> run_games(
      const Plan& plan, std::vector<GameSpec> games);
  // The games `matches` are the latest matches of (ExperimentQueries::links);
  // empty when the store cannot say.
  [[nodiscard]] std::map<std::int64_t, nlohmann::json> links(
      const std::vector<std::int64_t>& matches) const;

  // What every runner shares.
  struct Context {
    GameHost& host;
    store::TelemetryWriter& writer;
    net::EventHub& hub;
    ExperimentQueries& queries;
    boost::asio::thread_pool& worker;
    std::atomic<bool>& shutting_down;
  };

 private:
  void start_runner(std::int64_t id, Plan plan, std::vector<GameSpec> pending);

  GameHost& host_;
  store::TelemetryWriter& writer_;
  net::EventHub& hub_;
  std::unique_ptr<ExperimentQueries> queries_;
  Options options_;
  BundleImporter importer_;
  std::atomic<bool> shutting_down_{false};
  boost::asio::thread_pool worker_{1};
  Context context_;

  std::mutex mutex_;
  std::map<std::int64_t, std::shared_ptr<ExperimentRunner>> runners_;
  std::mt19937 seed_rng_;
  std::once_flag shutdown_once_;
};

// Runs one experiment's games, `parallel` at a time, and the faults of their
// arms (a task injected, robots killed, at the arm's cycles). Every method
// runs on the Context's worker thread (post to it); store writes are
// committed before the runner goes on (the worker may wait for them), a
// failed one is written again up to kWriteAttempts times, and a write that
// never landed ends the experiment failed (abandon()).
class ExperimentRunner : public std::enable_shared_from_this<ExperimentRunner> {
 public:
  ExperimentRunner(std::int64_t id, Plan plan, std::vector<GameSpec> pending,
                   Experiments::Context context);

  // Starts games up to `parallel`; finishes an experiment with nothing left.
  void schedule();
  // Stops the running games; the finished ones are kept, the pending stay.
  void stop();

 private:
  void on_game_end(const GameSpec& game, std::int64_t match, const GameEnd& end);
  // The arm's faults of `game` as cycles for its match to watch; each one
  // reached posts on_fault to the worker.
  [[nodiscard]] CycleWatch fault_watch(const GameSpec& game, std::shared_ptr<std::int64_t> match);
  void on_fault(const GameSpec& game, std::int64_t match, bool kill);
  // A write the record needs was not stored (after kWriteAttempts): stops
  // the running games and ends the experiment failed with `error` (the
  // first such error) once they ended; the pending games stay pending.
  void abandon(const std::string& error);
  // Ends the experiment (store, then stream) when nothing runs any more.
  void finish_if_done();
  void end_experiment(const std::string& status, const std::optional<std::string>& error);
  void publish(const std::optional<GameSpec>& game);

  const std::int64_t id_;
  const Plan plan_;
  Experiments::Context context_;
  std::deque<GameSpec> pending_;
  std::map<std::int64_t, GameSpec> running_;  // by match id
  bool stopping_ = false;
  bool over_ = false;
  std::optional<std::string> failure_;  // why abandon() stopped it
};

}  // namespace hamr::server::experiment
