#include "server/app/manager.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

#include <algorithm>
#include <deque>
#include <fstream>
#include <future>
#include <system_error>
#include <utility>

#include "server/api/match_request.hpp"
#include "server/app/match_recorder.hpp"
#include "server/match/match_state.hpp"
#include "server/match/server_option_check.hpp"
#include "server/store/recorder.hpp"

namespace hamr::server::app {

using nlohmann::json;
using api::ApiError;

namespace {

ApiError from_runner(const match::MatchError& error) {
  switch (error.code) {
    case match::MatchError::Code::RobotNotFound:
      return ApiError::not_found("robot.not_found", error.message);
    case match::MatchError::Code::NotRunning:
      return ApiError::conflict("match.not_running", error.message);
    case match::MatchError::Code::RobotNotRunning:
      return ApiError::conflict("robot.not_running", error.message);
    case match::MatchError::Code::RestartPending:
      return ApiError::conflict("robot.restart_pending", error.message);
    case match::MatchError::Code::ExternalTeam:
      return ApiError::conflict("team.external", error.message);
    case match::MatchError::Code::Busy:
      return ApiError::busy(error.message);
    case match::MatchError::Code::Internal:
      break;
  }
  return ApiError::internal(error.message);
}

template <typename T>
tl::expected<T, ApiError> from_store(store::Result<T> result) {
  if (!result) {
    return tl::make_unexpected(ApiError::from_store(result.error()));
  }
  return std::move(*result);
}

bool is_over(match::MatchStatus status) {
  return status != match::MatchStatus::Starting && status != match::MatchStatus::Running;
}

json optional_int(const std::optional<int>& value) {
  return value ? json(*value) : json(nullptr);
}

// Lays the runner's live process state over a stored robot object.
void overlay_robot(json& robot, const match::RobotInfo& live) {
  robot["state"] = match::to_string(live.state);
  robot["pid"] = optional_int(live.pid);
  robot["restarts"] = live.restarts;
  robot["killed_by_request"] = live.killed_by_request;
  if (live.exit) {
    robot["exit"] = {{"code", optional_int(live.exit->code)},
                     {"signal", optional_int(live.exit->signal)},
                     {"cycle", live.exit->cycle}};
  } else {
    robot["exit"] = nullptr;
  }
  robot["restart_pending"] = live.restart_pending ? json(*live.restart_pending) : json(nullptr);
  // An external team's goalie is known from the frames only.
  robot["goalie"] = live.goalie;
  if (live.position) {
    robot["position"] = {{"x", live.position->x}, {"y", live.position->y}};
  }
  robot["last_cycle"] = std::max(live.last_cycle, robot.value("last_cycle", 0));
  if (live.stamina) {
    robot["stamina"] = *live.stamina;
  }
}

// The last `tail` lines of the file at `path` ("" when it does not exist).
std::string tail_lines(const std::filesystem::path& path, int tail) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(std::move(line));
    if (lines.size() > static_cast<std::size_t>(tail)) {
      lines.pop_front();
    }
  }
  std::string text;
  for (const auto& kept : lines) {
    text += kept;
    text += '\n';
  }
  return text;
}

// The game log of `kind` in a match folder: the file the simulator renamed
// at the end (the one *.rcg or *.rcl that is not incomplete.*), else the one
// still being written.
std::optional<api::GameLogFile> find_game_log(const std::filesystem::path& folder,
                                              api::GameLogKind kind) {
  const std::string extension = kind == api::GameLogKind::Rcg ? ".rcg" : ".rcl";
  std::optional<api::GameLogFile> found;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (!entry.is_regular_file(error) || entry.path().extension() != extension) {
      continue;
    }
    const bool complete = entry.path().stem() != "incomplete";
    if (!found || (complete && !found->complete)) {
      found = api::GameLogFile{entry.path(), complete};
    }
  }
  return found;
}

}  // namespace

tl::expected<std::unique_ptr<Manager>, std::string> Manager::open(ManagerOptions options,
                                                                  net::EventHub& hub) {
  auto writer = store::TelemetryWriter::open(options.db_path, options.writer);
  if (!writer) {
    return tl::make_unexpected(
        fmt::format("cannot open {}: {}", options.db_path, writer.error().message));
  }
  auto aborted = (*writer)->call([](store::Recorder& recorder) {
                            return recorder.mark_interrupted_matches();
                          }).get();
  if (!aborted) {
    return tl::make_unexpected(
        fmt::format("cannot repair interrupted matches: {}", aborted.error().message));
  }
  auto queries = store::Queries::open((*writer)->uri());
  if (!queries) {
    return tl::make_unexpected(
        fmt::format("cannot read {}: {}", options.db_path, queries.error().message));
  }
  std::error_code error;
  std::filesystem::create_directories(options.data_dir / "matches", error);
  if (error) {
    return tl::make_unexpected(
        fmt::format("cannot create {}: {}", options.data_dir.string(), error.message()));
  }
  auto experiment_queries = experiment::ExperimentQueries::open((*writer)->uri());
  if (!experiment_queries) {
    return tl::make_unexpected(fmt::format("cannot read experiments of {}: {}", options.db_path,
                                           experiment_queries.error().message));
  }
  const auto matches_dir = options.data_dir / "matches";
  auto manager = std::make_unique<Manager>(std::move(options), hub, std::move(*writer),
                                           std::move(*queries), *aborted);
  experiment::Experiments::Options experiment_options;
  experiment_options.default_parallel =
      experiment::default_parallel(std::thread::hardware_concurrency());
  experiment_options.matches_dir = matches_dir;
  if (manager->options_.db_path != ":memory:") {
    experiment_options.database = manager->options_.db_path;
  }
  experiment_options.teams = &manager->options_.teams;
  manager->experiments_ = std::make_unique<experiment::Experiments>(
      *manager, *manager->writer_, hub, std::move(*experiment_queries), experiment_options);
  auto resumed = manager->experiments_->resume();
  if (!resumed) {
    return tl::make_unexpected(fmt::format("cannot resume experiments: {}", resumed.error()));
  }
  return manager;
}

Manager::Manager(ManagerOptions options, net::EventHub& hub,
                 std::unique_ptr<store::TelemetryWriter> writer,
                 std::unique_ptr<store::Queries> queries, int aborted_at_start)
    : options_(std::move(options)),
      hub_(hub),
      writer_(std::move(writer)),
      queries_(std::move(queries)),
      ports_(options_.port_base, options_.port_blocks),
      work_(boost::asio::make_work_guard(io_)),
      retention_timer_(io_),
      aborted_at_start_(aborted_at_start),
      seed_rng_(std::random_device{}()) {
  for (std::size_t i = 0; i < std::max<std::size_t>(1, options_.threads); ++i) {
    threads_.emplace_back([this] { io_.run(); });
  }
  if (options_.keep_matches || options_.keep_days) {
    apply_retention(options_.clock());
    schedule_retention();
  }
}

Manager::~Manager() { shutdown(); }

void Manager::stop_games(std::chrono::milliseconds timeout) {
  std::call_once(stop_games_once_, [this, timeout] {
    // The experiments first: the games this shutdown stops stay to be
    // played again by the next manager.
    if (experiments_) {
      experiments_->shutdown();
    }
    // stop_all's callback runs on a runner strand, i.e. on our io threads,
    // which keep running until every process is gone.
    auto stopped = std::make_shared<std::promise<void>>();
    registry_.stop_all([stopped] { stopped->set_value(); });
    stopped->get_future().wait_for(timeout);
  });
}

void Manager::shutdown(std::chrono::milliseconds timeout) {
  std::call_once(shutdown_once_, [this, timeout] {
    stop_games(timeout);
    if (auto flushed = writer_->flush(); !flushed) {
      spdlog::error("store: records lost at shutdown: {}", flushed.error().message);
    }
    work_.reset();
    io_.stop();
    for (auto& thread : threads_) {
      thread.join();
    }
  });
}

std::uint32_t Manager::choose_seed() {
  std::lock_guard lock(seed_mutex_);
  return std::uniform_int_distribution<std::uint32_t>(
      0, static_cast<std::uint32_t>(api::kMaxSeed))(seed_rng_);
}

void Manager::overlay_match(json& object) const {
  const auto runner = registry_.find(object.value("id", std::int64_t{0}));
  if (!runner) {
    return;
  }
  const auto info = runner->info();
  object["status"] = match::to_string(info.status);
  object["cycle"] = info.cycle;
  object["play_mode"] = info.play_mode;
  object["left"]["score"] = info.left_score;
  object["right"]["score"] = info.right_score;
  object["error"] = info.error ? json(*info.error) : json(nullptr);
  object["started_at"] = info.started_at ? json(iso_time(*info.started_at)) : json(nullptr);
  object["ended_at"] = info.ended_at ? json(iso_time(*info.ended_at)) : json(nullptr);
  object["ports"] = {{"player", info.player_port},
                     {"trainer", info.trainer_port},
                     {"coach", info.coach_port}};
}

tl::expected<json, ApiError> Manager::create_match(const match::MatchConfig& config) {
  return start_match(config, {});
}

tl::expected<std::int64_t, std::string> Manager::start_game(const match::MatchConfig& config,
                                                            experiment::GameHost::Ended ended,
                                                            experiment::CycleWatch watch) {
  auto object = start_match(
      config,
      [ended = std::move(ended)](const match::MatchInfo& info,
                                 const experiment::PossessionTally& possession) {
        ended({info.status, info.left_score, info.right_score, info.cycle,
               possession.left_cycles(), possession.right_cycles()});
      },
      std::move(watch));
  if (!object) {
    return tl::make_unexpected(object.error().message);
  }
  return object->value("id", std::int64_t{0});
}

void Manager::release_game(std::int64_t id, int cycle) {
  if (auto runner = registry_.find(id)) {
    runner->release_hold(cycle);
  }
}

void Manager::stop_game(std::int64_t id) {
  if (auto runner = registry_.find(id)) {
    runner->stop();
  }
}

std::optional<json> Manager::game_summary(std::int64_t id) {
  auto object = summary(id);
  return object ? std::optional<json>(std::move(*object)) : std::nullopt;
}

tl::expected<void, std::string> Manager::inject_task(std::int64_t id, rcss::Side side,
                                                     const json& body) {
  json request = body;
  request["side"] = match::side_name(side);
  auto task = api::parse_task_request(request);
  if (!task) {
    return tl::make_unexpected(task.error().message);
  }
  if (auto created = create_task(id, *task); !created) {
    return tl::make_unexpected(created.error().message);
  }
  return {};
}

tl::expected<void, std::string> Manager::kill_robot(std::int64_t id, rcss::Side side, int unum) {
  if (auto killed = kill_robot(id, store::RobotId{match::side_name(side), unum}); !killed) {
    return tl::make_unexpected(killed.error().message);
  }
  return {};
}

tl::expected<json, ApiError> Manager::start_match(
    const match::MatchConfig& config, MatchRecorder::Ended ended,
    experiment::CycleWatch watch) {
  if (config.kind == match::ServerKind::Embedded && !config.options.empty()) {
    // hamr-sim judges its own options, with a start's parser, before the
    // match exists: a bad value is the request's fault, not a failed match.
    if (auto checked = match::check_server_options(options_.sim_path, config.options); !checked) {
      const auto& error = checked.error();
      if (error.kind == match::OptionCheckError::Kind::Unavailable) {
        return tl::make_unexpected(ApiError::internal(error.message));
      }
      return tl::make_unexpected(ApiError::invalid(
          {{error.option ? "server.options." + *error.option : std::string("server.options"),
            error.message}}));
    }
  }
  store::NewMatch row;
  row.config = api::config_to_json(config);
  row.seed = config.seed;
  row.left_name = config.left.name;
  row.left_architecture = match::team_stack(config.left);
  row.right_name = config.right.name;
  row.right_architecture = match::team_stack(config.right);
  auto created = writer_->call([row, config](store::Recorder& recorder) -> store::Result<std::int64_t> {
    auto id = recorder.create_match(row);
    if (!id) {
      return id;
    }
    for (const auto* team : {&config.left, &config.right}) {
      const std::string side = team == &config.left ? "left" : "right";
      const auto goalie = match::goalie_unum(*team);
      for (int unum = 1; unum <= team->players; ++unum) {
        auto added =
            recorder.add_robot(*id, {store::RobotId{side, unum}, team->name, goalie == unum});
        if (!added) {
          return tl::make_unexpected(added.error());
        }
      }
    }
    return id;
  }).get();
  if (!created) {
    return tl::make_unexpected(ApiError::from_store(created.error()));
  }
  const std::int64_t id = *created;
  auto recorder = std::make_shared<MatchRecorder>(
      id, *writer_, hub_,
      [this](std::int64_t match, int task) -> std::optional<json> {
        auto object = queries_->task(match, task);
        return object ? std::optional<json>(std::move(*object)) : std::nullopt;
      },
      [strand = boost::asio::make_strand(io_)](std::function<void()> job) {
        boost::asio::post(strand, std::move(job));
      },
      std::move(ended));
  // A synchronous game holds at each watched cycle until release_game().
  const std::vector<int> hold_cycles = watch.cycles;
  if (!watch.cycles.empty()) {
    recorder->watch_cycles(std::move(watch.cycles), std::move(watch.reached));
  }
  match::RunnerOptions runner_options;
  runner_options.sim_path = options_.sim_path;
  runner_options.agent_path = options_.agent_path;
  runner_options.loopback_bind = options_.loopback_bind;
  runner_options.match_dir = options_.data_dir / "matches" / std::to_string(id);
  auto runner = match::MatchRunner::create(io_, id, config, runner_options, &ports_, recorder);
  runner->hold_at(hold_cycles);
  registry_.add(runner);
  if (auto started = runner->start(); !started) {
    const auto error = from_runner(started.error());
    store::MatchUpdate update;
    update.status = "failed";
    update.ended_at = "now";
    update.error = error.message;
    writer_->call([id, update](store::Recorder& r) { return r.update_match(id, update); }).wait();
    return tl::make_unexpected(error);
  }
  return match(id);
}

void Manager::link_experiments(std::vector<json*> matches) const {
  std::vector<std::int64_t> ids;
  for (const json* object : matches) {
    ids.push_back(object->value("id", std::int64_t{0}));
  }
  auto links = experiments_ ? experiments_->links(ids)
                            : std::map<std::int64_t, json>{};
  for (json* object : matches) {
    const auto found = links.find(object->value("id", std::int64_t{0}));
    (*object)["experiment"] = found != links.end() ? found->second : json(nullptr);
  }
}

tl::expected<json, ApiError> Manager::list_matches(const api::MatchListQuery& query) {
  auto list = from_store(queries_->list_matches(query.filter, query.page));
  if (list) {
    std::vector<json*> items;
    for (auto& item : (*list)["items"]) {
      overlay_match(item);
      items.push_back(&item);
    }
    link_experiments(std::move(items));
  }
  return list;
}

tl::expected<json, ApiError> Manager::match(std::int64_t id) {
  auto object = from_store(queries_->match(id));
  if (object) {
    overlay_match(*object);
    link_experiments({&*object});
  }
  return object;
}

tl::expected<std::shared_ptr<match::MatchRunner>, ApiError> Manager::live_runner(std::int64_t id) {
  auto object = match(id);
  if (!object) {
    return tl::make_unexpected(object.error());
  }
  auto runner = registry_.find(id);
  if (!runner || is_over(runner->info().status)) {
    return tl::make_unexpected(ApiError::conflict(
        "match.not_running",
        fmt::format("match {} is {}", id, (*object).value("status", std::string("over")))));
  }
  return runner;
}

tl::expected<json, ApiError> Manager::stop_match(std::int64_t id) {
  auto runner = live_runner(id);
  if (!runner) {
    return tl::make_unexpected(runner.error());
  }
  (*runner)->stop();
  return match(id);
}

tl::expected<std::int64_t, ApiError> Manager::matches_running() { return registry_.running(); }

tl::expected<json, ApiError> Manager::robots(std::int64_t id) {
  auto list = from_store(queries_->robots(id));
  if (!list) {
    return list;
  }
  for (auto& item : (*list)["items"]) {
    // A live restart is the runner's to say (below); none without one.
    item["restart_pending"] = nullptr;
  }
  if (auto runner = registry_.find(id)) {
    for (const auto& live : runner->robots()) {
      for (auto& item : (*list)["items"]) {
        if (item.value("id", "") == live.id) {
          overlay_robot(item, live);
        }
      }
    }
  }
  return list;
}

tl::expected<json, ApiError> Manager::robot_json(std::int64_t id, const store::RobotId& robot) {
  auto object = from_store(queries_->robot(id, robot.str()));
  if (!object) {
    return object;
  }
  (*object)["restart_pending"] = nullptr;
  if (auto runner = registry_.find(id)) {
    if (auto live = runner->robot(robot.str())) {
      overlay_robot(*object, *live);
    }
  }
  return object;
}

tl::expected<json, ApiError> Manager::kill_robot(std::int64_t id, const store::RobotId& robot) {
  if (auto known = robot_json(id, robot); !known) {
    return known;
  }
  auto runner = live_runner(id);
  if (!runner) {
    return tl::make_unexpected(runner.error());
  }
  if (auto killed = (*runner)->kill_robot(robot.str()); !killed) {
    return tl::make_unexpected(from_runner(killed.error()));
  }
  // The robot as the signal went out: its exit is not known yet, but the
  // kill is on record.
  auto object = robot_json(id, robot);
  if (object) {
    (*object)["killed_by_request"] = true;
  }
  return object;
}

tl::expected<json, ApiError> Manager::restart_robot(std::int64_t id, const store::RobotId& robot) {
  if (auto known = robot_json(id, robot); !known) {
    return known;
  }
  auto runner = live_runner(id);
  if (!runner) {
    return tl::make_unexpected(runner.error());
  }
  if (auto restarted = (*runner)->restart_robot(robot.str()); !restarted) {
    return tl::make_unexpected(from_runner(restarted.error()));
  }
  return robot_json(id, robot);
}

tl::expected<std::string, ApiError> Manager::robot_log(std::int64_t id,
                                                       const store::RobotId& robot, int tail) {
  if (auto known = robot_json(id, robot); !known) {
    return tl::make_unexpected(known.error());
  }
  const auto folder = options_.data_dir / "matches" / std::to_string(id);
  std::filesystem::path path = folder / (robot.str() + ".log");
  // An external team's robots share their command's log (CommandTeam).
  if (std::error_code error; !std::filesystem::exists(path, error)) {
    path = folder / (robot.side + "-team.log");
  }
  if (auto runner = registry_.find(id)) {
    if (auto live = runner->robot(robot.str()); live && !live->log.empty()) {
      path = live->log;
    }
  }
  return tail_lines(path, tail);
}

tl::expected<json, ApiError> Manager::create_task(std::int64_t id, const api::TaskRequest& task) {
  auto runner = live_runner(id);
  if (!runner) {
    return tl::make_unexpected(runner.error());
  }
  // Refused before the task is stored: an external team reads no tasks.
  if (auto takes = (*runner)->takes_control(task.side); !takes) {
    return tl::make_unexpected(from_runner(takes.error()));
  }
  if (task.robot) {
    auto live = (*runner)->robot(task.robot->str());
    if (!live) {
      return tl::make_unexpected(from_runner(live.error()));
    }
    if (live->state != match::RobotState::Running) {
      // As a kill of it would answer: the match goes on, the robot does not.
      return tl::make_unexpected(ApiError::conflict(
          "robot.not_running", fmt::format("robot {} has no live process (it is {})",
                                           task.robot->str(), match::to_string(live->state))));
    }
  }
  store::NewTask row;
  row.side = match::side_name(task.side);
  row.kind = task.kind;
  row.params = task.params;
  row.priority = task.priority;
  row.deadline_cycles = task.deadline_cycles;
  row.robots_needed = task.robots_needed;
  if (task.robot) {
    row.robot = task.robot->str();
  }
  row.created_cycle = (*runner)->info().cycle;
  auto created =
      writer_->call([id, row](store::Recorder& recorder) { return recorder.create_task(id, row); })
          .get();
  if (!created) {
    return tl::make_unexpected(ApiError::from_store(created.error()));
  }
  const std::string line = task.inject_line(*created);
  if (task.robot) {
    if (auto sent = (*runner)->send_control(task.robot->str(), line); !sent) {
      return tl::make_unexpected(from_runner(sent.error()));
    }
  } else if (auto sent = (*runner)->send_control_side(task.side, line); !sent) {
    return tl::make_unexpected(from_runner(sent.error()));
  }
  return from_store(queries_->task(id, *created));
}

tl::expected<json, ApiError> Manager::tasks(std::int64_t id, const api::TaskListQuery& query) {
  return from_store(queries_->tasks(id, query.filter, query.page));
}

tl::expected<json, ApiError> Manager::task(std::int64_t id, int task) {
  return from_store(queries_->task(id, task));
}

tl::expected<json, ApiError> Manager::cancel_task(std::int64_t id, int task) {
  auto existing = from_store(queries_->task(id, task));
  if (!existing) {
    return existing;
  }
  // The tasks of a match that is over ended with it (expired).
  auto runner = live_runner(id);
  if (!runner) {
    return tl::make_unexpected(runner.error());
  }
  const int cycle = (*runner)->info().cycle;
  // The store decides against the task's status at the write: a task that
  // became final meanwhile is refused (task.final), not cancelled twice.
  auto cancelled = writer_->call([id, task, cycle](store::Recorder& recorder) {
                            return recorder.cancel_task(id, task, cycle);
                          }).get();
  if (!cancelled) {
    return tl::make_unexpected(ApiError::from_store(cancelled.error()));
  }
  const auto side = existing->value("side", "left") == "left" ? rcss::Side::Left
                                                              : rcss::Side::Right;
  (void)(*runner)->send_control_side(side, api::cancel_line(task));
  auto object = from_store(queries_->task(id, task));
  if (object) {
    hub_.publish(match_topic(id),
                 net::HubMessage::make(
                     json{{"type", "task"}, {"match", id}, {"task", *object}}.dump()));
  }
  return object;
}

tl::expected<json, ApiError> Manager::history(std::int64_t id, store::HistoryKind kind,
                                              const api::HistoryQuery& query) {
  return from_store(queries_->history(id, kind, query.filter, query.page));
}

tl::expected<std::string, ApiError> Manager::history_csv(std::int64_t id, store::HistoryKind kind,
                                                         const api::HistoryQuery& query) {
  return from_store(queries_->history_csv(id, kind, query.filter, query.page));
}

tl::expected<store::HistoryCsvChunk, ApiError> Manager::history_csv_chunk(
    std::int64_t id, store::HistoryKind kind, const store::HistoryFilter& filter,
    std::optional<store::HistoryCursor> after, std::int64_t offset, int rows) {
  return from_store(queries_->history_csv_chunk(id, kind, filter, after, offset, rows));
}

tl::expected<json, ApiError> Manager::message_counts(std::int64_t id, int from, int to) {
  return from_store(queries_->message_counts(id, from, to));
}

tl::expected<json, ApiError> Manager::message_series(std::int64_t id, int width,
                                                     const std::string& direction) {
  return from_store(queries_->message_series(id, width, direction));
}

tl::expected<json, ApiError> Manager::utility_series(std::int64_t id, int width) {
  return from_store(queries_->utility_series(id, width));
}

tl::expected<json, ApiError> Manager::summary(std::int64_t id) {
  auto object = from_store(queries_->summary(id));
  if (object) {
    if (auto runner = registry_.find(id)) {
      const auto info = runner->info();
      (*object)["status"] = match::to_string(info.status);
      (*object)["score"] = {{"left", info.left_score}, {"right", info.right_score}};
      (*object)["cycles"] = std::max(info.cycle, object->value("cycles", 0));
    }
  }
  return object;
}

tl::expected<void, ApiError> Manager::delete_match(std::int64_t id) {
  auto object = match(id);
  if (!object) {
    return tl::make_unexpected(object.error());
  }
  if (auto runner = registry_.find(id); runner && !is_over(runner->info().status)) {
    return tl::make_unexpected(ApiError::conflict(
        "match.running",
        fmt::format("match {} is {}: stop it first", id, match::to_string(runner->info().status))));
  }
  // The store refuses too (a match it records as starting or running).
  auto deleted =
      writer_->call([id](store::Recorder& recorder) { return recorder.delete_match(id); }).get();
  if (!deleted) {
    return tl::make_unexpected(ApiError::from_store(deleted.error()));
  }
  registry_.remove(id);
  std::error_code error;
  std::filesystem::remove_all(options_.data_dir / "matches" / std::to_string(id), error);
  if (error) {
    spdlog::warn("match {} deleted, but not its folder: {}", id, error.message());
  }
  return {};
}

std::vector<std::int64_t> Manager::apply_retention(std::chrono::system_clock::time_point now) {
  std::vector<std::int64_t> deleted;
  auto expired = queries_->matches_past_retention(options_.keep_matches, options_.keep_days,
                                                  iso_time(now));
  if (!expired) {
    spdlog::error("retention: cannot list matches: {}", expired.error().message);
    return deleted;
  }
  for (const auto id : *expired) {
    if (auto done = delete_match(id); done) {
      deleted.push_back(id);
    } else {
      spdlog::warn("retention: match {} kept: {}", id, done.error().message);
    }
  }
  if (!deleted.empty()) {
    spdlog::info("retention: deleted {} match(es), {} to {}", deleted.size(), deleted.front(),
                 deleted.back());
  }
  return deleted;
}

void Manager::schedule_retention() {
  retention_timer_.expires_after(std::chrono::hours(24));
  retention_timer_.async_wait([this](const boost::system::error_code& error) {
    if (error) {
      return;  // cancelled: the manager is shutting down
    }
    apply_retention(options_.clock());
    schedule_retention();
  });
}

tl::expected<api::GameLogFile, ApiError> Manager::game_log(std::int64_t id,
                                                           api::GameLogKind kind) {
  if (auto known = from_store(queries_->match(id)); !known) {
    return tl::make_unexpected(known.error());
  }
  const auto found = find_game_log(options_.data_dir / "matches" / std::to_string(id), kind);
  if (!found) {
    return tl::make_unexpected(ApiError::not_found(
        "log.not_found",
        fmt::format("match {} has no {} game log in its folder (logging off, an external "
                    "server, or the server never started)",
                    id, kind == api::GameLogKind::Rcg ? "RCG" : "RCL")));
  }
  return *found;
}

tl::expected<net::Subscription, ApiError> Manager::subscribe(std::optional<std::int64_t> id) {
  net::Subscription subscription;
  if (!id) {
    subscription.topics.emplace_back(net::EventHub::kAllTopic);
    return subscription;
  }
  auto object = match(*id);
  if (!object) {
    return tl::make_unexpected(object.error());
  }
  subscription.topics.push_back(match_topic(*id));
  subscription.initial.push_back(net::HubMessage::make(status_message(*object).dump()));
  return subscription;
}

}  // namespace hamr::server::app
