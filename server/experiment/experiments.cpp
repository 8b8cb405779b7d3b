#include "server/experiment/experiments.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>

#include <exception>
#include <utility>

#include "server/api/match_request.hpp"
#include "server/experiment/disk_need.hpp"
#include "server/experiment/kill_summary.hpp"
#include "server/experiment/stats/experiment_statistics.hpp"
#include "server/store/csv.hpp"
#include "server/store/recorder.hpp"

namespace hamr::server::experiment {

using nlohmann::json;
using api::ApiError;

namespace {

// A store write committed before the caller goes on, its failures (a
// rolled-back batch, an exception of the work) as values. The writer commits
// many producers' work in one transaction, so a batch rolled back for
// another's failure takes this write with it: a failed write is made again,
// kWriteAttempts times in all, and only then reported.
template <class F>
auto store_call(store::TelemetryWriter& writer, const F& work)
    -> std::invoke_result_t<const F&, store::Recorder&> {
  for (int attempt = 1;; ++attempt) {
    std::invoke_result_t<const F&, store::Recorder&> result;
    try {
      result = writer.call(work).get();
    } catch (const std::exception& e) {
      result = tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
    }
    if (result || attempt == kWriteAttempts) {
      return result;
    }
    spdlog::warn("experiment store write not stored ({}), writing it again",
                 result.error().message);
  }
}

// An arm's robustness outcomes over its finished games: the share of
// injected tasks completed, the re-award delays after kills (and how many
// kills saw none), and the studied team's messages a game.
json arm_outcomes(const std::vector<const json*>& games) {
  long long injected = 0, completed = 0, unreawarded = 0;
  json delays = json::array();
  double delay_sum = 0;
  json messages = {{"sent", 0.0}, {"heard", 0.0}, {"blocked", 0.0}};
  for (const json* game : games) {
    if ((*game)["tasks"].is_object()) {
      injected += (*game)["tasks"].value("injected", 0);
      completed += (*game)["tasks"].value("completed", 0);
    }
    if ((*game)["kills"].is_array()) {
      for (const auto& kill : (*game)["kills"]) {
        if (kill["reawarded_after_cycles"].is_number()) {
          delays.push_back(kill["reawarded_after_cycles"]);
          delay_sum += kill["reawarded_after_cycles"].get<double>();
        } else {
          ++unreawarded;
        }
      }
    }
    if ((*game)["messages"].is_object()) {
      for (const auto& [layer, counts] : (*game)["messages"]["studied"].items()) {
        for (const char* kind : {"sent", "heard", "blocked"}) {
          messages[kind] = messages[kind].get<double>() + counts.value(kind, 0);
        }
      }
    }
  }
  const double n = static_cast<double>(games.size());
  for (const char* kind : {"sent", "heard", "blocked"}) {
    messages[kind] = n > 0 ? json(messages[kind].get<double>() / n) : json(nullptr);
  }
  return {{"tasks_injected", injected},
          {"tasks_completed", completed},
          {"task_completion", injected > 0 ? json(static_cast<double>(completed) / static_cast<double>(injected))
                                           : json(nullptr)},
          {"reawarded_after_cycles", delays},
          {"reaward_mean_cycles",
           delays.empty() ? json(nullptr) : json(delay_sum / static_cast<double>(delays.size()))},
          {"kills_not_reawarded", unreawarded},
          {"studied_messages_per_game", messages}};
}

ApiError from_store(const store::StoreError& error) {
  if (error.code == kExperimentNotFound) {
    return ApiError::not_found(error.code, error.message);
  }
  return ApiError::from_store(error);
}

template <typename T>
tl::expected<T, ApiError> checked(store::Result<T> result) {
  if (!result) {
    return tl::make_unexpected(from_store(result.error()));
  }
  return std::move(*result);
}

}  // namespace

ExperimentRunner::ExperimentRunner(std::int64_t id, Plan plan, std::vector<GameSpec> pending,
                                   Experiments::Context context)
    : id_(id),
      plan_(std::move(plan)),
      context_(context),
      pending_(pending.begin(), pending.end()) {}

void ExperimentRunner::schedule() {
  if (over_ || context_.shutting_down) {
    return;
  }
  while (!stopping_ && !pending_.empty() &&
         static_cast<int>(running_.size()) < plan_.parallel) {
    const GameSpec game = pending_.front();
    // The end is reported from the recorder's thread; the runner takes it
    // on its worker, after this loop (so the match id is known by then).
    auto match = std::make_shared<std::int64_t>(0);
    auto started = context_.host.start_game(
        game_config(plan_, game),
        [self = shared_from_this(), game, match](const GameEnd& end) {
          boost::asio::post(self->context_.worker,
                            [self, game, match, end] { self->on_game_end(game, *match, end); });
        },
        fault_watch(game, match));
    if (!started) {
      if (running_.empty()) {
        end_experiment("failed", fmt::format("game {} of arm {} could not start: {}", game.game,
                                             plan_.arms[game.arm].name, started.error()));
      }
      // Else it is tried again when a running game ends.
      return;
    }
    *match = *started;
    pending_.pop_front();
    running_.emplace(*started, game);
    if (auto stored = store_call(context_.writer, [id = id_, game, m = *started](
                                                      store::Recorder& recorder) {
          return writes::game_started(recorder.database(), id, game, m);
        });
        !stored) {
      // A game the record does not link to its match must not be played.
      abandon(fmt::format("game {} of arm {} started as match {} but that was not recorded: {}",
                          game.game, plan_.arms[game.arm].name, *started,
                          stored.error().message));
      return;
    }
    publish(game);
  }
  finish_if_done();
}

void ExperimentRunner::abandon(const std::string& error) {
  spdlog::error("experiment {}: {}; stopping it", id_, error);
  if (!failure_) {
    failure_ = error;
  }
  stopping_ = true;
  for (const auto& [match, game] : running_) {
    context_.host.stop_game(match);
  }
  finish_if_done();
}

CycleWatch ExperimentRunner::fault_watch(const GameSpec& game,
                                         std::shared_ptr<std::int64_t> match) {
  const Faults& faults = plan_.arms[game.arm].faults;
  // (cycle, is a kill), in cycle order: the task comes before the kills.
  std::vector<std::pair<int, bool>> actions;
  if (faults.task) {
    actions.emplace_back(faults.task->cycle, false);
  }
  if (faults.kill && faults.kill->count > 0) {
    actions.emplace_back(faults.kill->cycle, true);
  }
  CycleWatch watch;
  for (const auto& [cycle, kill] : actions) {
    watch.cycles.push_back(cycle);
  }
  if (!actions.empty()) {
    watch.reached = [self = shared_from_this(), game, match, actions](std::size_t i) {
      boost::asio::post(self->context_.worker, [self, game, match, action = actions.at(i)] {
        self->on_fault(game, *match, action.second);
        // Whatever on_fault did or refused, the game goes on from here.
        self->context_.host.release_game(*match, action.first);
      });
    };
  }
  return watch;
}

void ExperimentRunner::on_fault(const GameSpec& game, std::int64_t match, bool kill) {
  if (context_.shutting_down || running_.count(match) == 0) {
    return;
  }
  if (!kill) {
    if (auto injected = context_.host.inject_task(match, game.studied_side,
                                                  plan_.arms[game.arm].faults.task->body);
        !injected) {
      spdlog::warn("experiment {}: task not injected into match {}: {}", id_, match,
                   injected.error());
    }
    return;
  }
  for (const int unum : kill_targets(plan_, game)) {
    if (auto killed = context_.host.kill_robot(match, game.studied_side, unum); !killed) {
      spdlog::warn("experiment {}: robot {} of match {} not killed: {}", id_, unum, match,
                   killed.error());
    }
  }
}

void ExperimentRunner::stop() {
  if (over_) {
    return;
  }
  stopping_ = true;
  for (const auto& [match, game] : running_) {
    context_.host.stop_game(match);
  }
  finish_if_done();
}

void ExperimentRunner::on_game_end(const GameSpec& game, std::int64_t match, const GameEnd& end) {
  // A shutting-down manager's matches end because it stops them: the games
  // stay running in the store and the next manager plays them again.
  if (context_.shutting_down || running_.erase(match) == 0) {
    return;
  }
  GameOutcome outcome;
  switch (end.status) {
    case match::MatchStatus::Finished: {
      const bool left = game.studied_side == rcss::Side::Left;
      outcome.state = "finished";
      outcome.studied_score = left ? end.left_score : end.right_score;
      outcome.opponent_score = left ? end.right_score : end.left_score;
      outcome.cycles = end.cycles;
      outcome.summary = context_.host.game_summary(match);
      if (outcome.summary) {
        (*outcome.summary)["possession"] = {{"left", end.possession_left},
                                            {"right", end.possession_right}};
        if (auto auction = context_.queries.auction_counts(match)) {
          (*outcome.summary)["auction"] = std::move(*auction);
        }
      }
      break;
    }
    case match::MatchStatus::Stopped:
      outcome.state = "stopped";
      break;
    default:
      outcome.state = "failed";
      break;
  }
  const auto record = [this, &game](const GameOutcome& written) {
    return store_call(context_.writer, [id = id_, game, written](store::Recorder& recorder) {
      return writes::game_ended(recorder.database(), id, game, written);
    });
  };
  if (auto stored = record(outcome); !stored) {
    // The outcome is lost: the game is recorded failed (a write without
    // the outcome's data may still land) and the experiment ends failed
    // with the reason, so no reader takes the game for unplayed or its
    // arm's sample for whole. If even that is refused, the game stays
    // running in the store and the next manager plays it again.
    const std::string lost = fmt::format(
        "the end of game {} of arm {} (match {}, {}) was not recorded: {}", game.game,
        plan_.arms[game.arm].name, match, outcome.state, stored.error().message);
    if (outcome.state != "failed") {
      GameOutcome failed;
      failed.state = "failed";
      (void)record(failed);
    }
    publish(game);
    abandon(lost);
    return;
  }
  publish(game);
  schedule();
}

void ExperimentRunner::finish_if_done() {
  if (over_ || !running_.empty() || (!pending_.empty() && !stopping_)) {
    return;
  }
  if (failure_) {
    end_experiment("failed", failure_);
  } else {
    end_experiment(stopping_ ? "stopped" : "finished", std::nullopt);
  }
}

void ExperimentRunner::end_experiment(const std::string& status,
                                      const std::optional<std::string>& error) {
  over_ = true;
  if (auto stored = store_call(context_.writer, [id = id_, status, error](
                                                    store::Recorder& recorder) {
        return writes::ended(recorder.database(), id, status, error);
      });
      !stored) {
    spdlog::error("experiment {}: its end ({}) not recorded: {}", id_, status,
                  stored.error().message);
  }
  publish(std::nullopt);
}

void ExperimentRunner::publish(const std::optional<GameSpec>& game) {
  auto object = context_.queries.experiment(id_, game.has_value());
  if (!object) {
    return;
  }
  json message = {{"type", "experiment"},
                  {"experiment", id_},
                  {"status", (*object)["status"]},
                  {"progress", (*object)["progress"]}};
  if (game) {
    for (const auto& row : (*object)["games"]) {
      if (row.value("arm", -1) == game->arm && row.value("game", -1) == game->game) {
        message["game"] = row;
      }
    }
  }
  context_.hub.publish(std::string(net::EventHub::kAllTopic),
                       net::HubMessage::make(message.dump()));
}

Experiments::Experiments(GameHost& host, store::TelemetryWriter& writer, net::EventHub& hub,
                         std::unique_ptr<ExperimentQueries> queries, Options options)
    : host_(host),
      writer_(writer),
      hub_(hub),
      queries_(std::move(queries)),
      options_(options),
      importer_(writer, options_.matches_dir),
      context_{host_, writer_, hub_, *queries_, worker_, shutting_down_},
      seed_rng_(std::random_device{}()) {}

Experiments::~Experiments() { shutdown(); }

void Experiments::shutdown() {
  std::call_once(shutdown_once_, [this] {
    shutting_down_ = true;
    worker_.join();
  });
}

void Experiments::start_runner(std::int64_t id, Plan plan, std::vector<GameSpec> pending) {
  auto runner = std::make_shared<ExperimentRunner>(id, std::move(plan), std::move(pending),
                                                   context_);
  {
    std::lock_guard lock(mutex_);
    runners_[id] = runner;
  }
  boost::asio::post(worker_, [runner] { runner->schedule(); });
}

tl::expected<int, std::string> Experiments::resume() {
  auto ids = store_call(writer_, [](store::Recorder& recorder) {
    return writes::requeue_interrupted(recorder.database());
  });
  if (!ids) {
    return tl::make_unexpected(ids.error().message);
  }
  for (const std::int64_t id : *ids) {
    auto document = queries_->plan(id);
    auto games = queries_->games(id);
    if (!document || !games) {
      return tl::make_unexpected(fmt::format("cannot read experiment {}", id));
    }
    auto plan = parse_plan_document(*document, "plan", 0, 1);
    if (!plan) {
      // The plan was valid when it was stored; a binary that refuses it now
      // (an architecture gone) cannot go on with it.
      std::string reason = plan.error().message;
      for (const auto& detail : plan.error().details) {
        reason += fmt::format("; {}: {}", detail.field, detail.message);
      }
      (void)store_call(writer_, [id, reason](store::Recorder& recorder) {
        return writes::ended(recorder.database(), id, "failed",
                             "cannot resume: " + reason);
      });
      continue;
    }
    std::vector<GameSpec> pending;
    for (const auto& game : *games) {
      if (game.state == "pending") {
        pending.push_back(game.spec);
      }
    }
    spdlog::info("experiment {}: resumed, {} games to play", id, pending.size());
    start_runner(id, std::move(*plan), std::move(pending));
  }
  return static_cast<int>(ids->size());
}

tl::expected<json, ApiError> Experiments::create_experiment(const json& body) {
  std::uint32_t seed = 0;
  {
    std::lock_guard lock(mutex_);
    seed = std::uniform_int_distribution<std::uint32_t>(
        0, static_cast<std::uint32_t>(api::kMaxSeed))(seed_rng_);
  }
  auto plan = parse_experiment_request(body, seed, options_.default_parallel,
                                       options_.teams ? *options_.teams : api::TeamCatalog::none());
  if (!plan) {
    return tl::make_unexpected(plan.error());
  }
  auto id = store_call(writer_, [plan = *plan](store::Recorder& recorder) {
    return writes::create(recorder.database(), plan);
  });
  if (!id) {
    return tl::make_unexpected(from_store(id.error()));
  }
  start_runner(*id, *plan, plan_games(*plan));
  auto object = experiment(*id);
  if (object) {
    (*object)["warnings"] = disk_warnings(estimate_disk_need(*plan), options_.database,
                                          options_.matches_dir);
    for (const auto& warning : (*object)["warnings"]) {
      spdlog::warn("experiment {}: {}", *id, warning.get<std::string>());
    }
  }
  return object;
}

tl::expected<std::int64_t, ApiError> Experiments::run_games(const Plan& plan,
                                                           std::vector<GameSpec> games) {
  auto id = store_call(writer_, [&plan, &games](store::Recorder& recorder) {
    return writes::create(recorder.database(), plan, games);
  });
  if (!id) {
    return tl::make_unexpected(from_store(id.error()));
  }
  start_runner(*id, plan, std::move(games));
  return *id;
}

tl::expected<json, ApiError> Experiments::import_bundles(const json& body) {
  auto request = parse_import_request(body);
  if (!request) {
    return tl::make_unexpected(request.error());
  }
  auto result = importer_.import(*request);
  if (!result) {
    return result;
  }
  auto object = checked(queries_->experiment((*result)["experiment"].get<std::int64_t>(), false));
  if (!object) {
    return object;
  }
  (*result)["experiment"] = std::move(*object);
  return result;
}

tl::expected<json, ApiError> Experiments::list_experiments(const store::Page& page) {
  return checked(queries_->list(page.limit, page.offset));
}

json Experiments::plans() const {
  json documents = json::array();
  for (const auto& name : ready_made_plan_names()) {
    documents.push_back(*ready_made_plan(name));
  }
  return {{"plans", std::move(documents)}};
}

tl::expected<json, ApiError> Experiments::experiment(std::int64_t id) {
  return checked(queries_->experiment(id, true));
}

tl::expected<json, ApiError> Experiments::stop_experiment(std::int64_t id) {
  auto object = checked(queries_->experiment(id, false));
  if (!object) {
    return object;
  }
  std::shared_ptr<ExperimentRunner> runner;
  {
    std::lock_guard lock(mutex_);
    if (const auto found = runners_.find(id); found != runners_.end()) {
      runner = found->second;
    }
  }
  if ((*object)["status"] != "running" || !runner) {
    return tl::make_unexpected(ApiError::conflict(
        "experiment.not_running",
        fmt::format("experiment {} is {}", id, (*object)["status"].get<std::string>())));
  }
  // Recorded at once, so the answer and every read after it say stopped;
  // the runner then stops the running games (their matches end stopped).
  if (auto stored = store_call(writer_, [id](store::Recorder& recorder) {
        return writes::ended(recorder.database(), id, "stopped", std::nullopt);
      });
      !stored) {
    return tl::make_unexpected(from_store(stored.error()));
  }
  boost::asio::post(worker_, [runner] { runner->stop(); });
  return experiment(id);
}

tl::expected<json, ApiError> Experiments::experiment_report(std::int64_t id) {
  auto object = checked(queries_->experiment(id, true));
  if (!object) {
    return object;
  }
  const json& arms = (*object)["plan"]["arms"];
  std::vector<stats::ArmSample> samples;
  std::vector<std::vector<const json*>> finished(arms.size());
  for (const auto& arm : arms) {
    samples.push_back({arm.value("name", ""), {}});
  }
  for (const auto& game : (*object)["games"]) {
    const auto arm = game.value("arm", 0);
    if (game.value("state", "") == "finished" && arm >= 0 &&
        static_cast<std::size_t>(arm) < samples.size() && game["goal_diff"].is_number()) {
      samples[arm].values.push_back(game["goal_diff"].get<double>());
      finished[arm].push_back(&game);
    }
  }
  stats::BootstrapOptions bootstrap;
  bootstrap.seed = static_cast<std::uint32_t>((*object).value("seed", std::int64_t{1}));
  bootstrap.resamples = options_.bootstrap_resamples;
  const auto pairs = stats::all_pairs(samples.size());
  auto analysed = stats::analyse_experiment(samples, pairs, bootstrap);
  if (!analysed) {
    return tl::make_unexpected(ApiError::internal(analysed.error().message));
  }
  json statistics = stats::to_json(*analysed);
  for (std::size_t a = 0; a < statistics["arms"].size() && a < arms.size(); ++a) {
    statistics["arms"][a]["arm"] = a;
    statistics["arms"][a]["name"] = arms[a].value("name", "");
    statistics["arms"][a]["games"] = arms[a].value("games", 0);
    statistics["arms"][a]["outcomes"] = arm_outcomes(finished[a]);
    statistics["arms"][a]["goal_diffs"] = samples[a].values;
  }
  object->erase("games");
  json by_kills = kill_summary((*object)["plan"], statistics["arms"]);
  return json{{"experiment", std::move(*object)},
              {"statistic", "goal_diff"},
              {"arms", std::move(statistics["arms"])},
              {"comparisons", std::move(statistics["comparisons"])},
              {"by_kills", std::move(by_kills)}};
}

std::map<std::int64_t, json> Experiments::links(const std::vector<std::int64_t>& matches) const {
  auto found = queries_->links(matches);
  if (!found) {
    spdlog::warn("experiments: cannot link matches: {}", found.error().message);
    return {};
  }
  return std::move(*found);
}

tl::expected<std::string, ApiError> Experiments::experiment_report_csv(std::int64_t id) {
  auto object = checked(queries_->experiment(id, true));
  if (!object) {
    return tl::make_unexpected(object.error());
  }
  json rows = json::array();
  for (const auto& game : (*object)["games"]) {
    rows.push_back(report_csv_row(id, game));
  }
  return store::to_csv(report_csv_columns(), rows);
}

}  // namespace hamr::server::experiment
