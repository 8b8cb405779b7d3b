#include "server/match/agent_team.hpp"

#include <algorithm>
#include <charconv>
#include <system_error>
#include <utility>

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>

namespace hamr::server::match {

namespace asio = boost::asio;
using supervisor::ExitStatus;
using supervisor::Process;
using supervisor::ProcessSpec;

namespace {

// Exit status of hamr-agent when it could not join the server.
constexpr int kAgentNoConnection = 3;
// Why a restart waits (RobotInfo::restart_pending).
constexpr const char* kRestartAskedDuringPlay =
    "the server refuses a reconnect during play_on: the robot restarts at the next stoppage";
constexpr const char* kReconnectRefused =
    "the server refused the reconnect (play resumed first): the robot restarts at the next "
    "stoppage";

// How long a robot's telemetry waits in its pipe between two reads of it
// (ProcessSpec::read_batching): a robot writes a decision's lines every
// cycle, a few hundred times a second in synchronous play, and reading each
// write as it came made the manager's I/O threads wake for every one. What
// waits on a robot's lines (a kill's or a control's hold) waits this much
// longer; a live view, a frame or two.
constexpr std::chrono::milliseconds kTelemetryReadBatching{20};

// The integer after `"key":` in a JSON line, without parsing the whole line
// (telemetry keys are unique and written compactly).
std::optional<int> json_int(std::string_view line, std::string_view key) {
  std::string pattern = "\"";
  pattern += key;
  pattern += "\":";
  const auto at = line.find(pattern);
  if (at == std::string_view::npos) {
    return std::nullopt;
  }
  const char* begin = line.data() + at + pattern.size();
  int value = 0;
  const auto [end, error] = std::from_chars(begin, line.data() + line.size(), value);
  if (error != std::errc() || end == begin) {
    return std::nullopt;
  }
  return value;
}

// How long a killed robot may take to report its decision of the kill's
// cycle before it gets its SIGKILL anyway (kill_robot): a robot decides a
// cycle in milliseconds, so only a wedged one waits this long.
constexpr std::chrono::seconds kKillDecisionWait{10};

}  // namespace

AgentTeam::AgentTeam(TeamHost& host, rcss::Side side, const TeamConfig& team,
                     std::filesystem::path agent_path)
    : host_(host),
      side_(side),
      team_(team),
      agent_path_(std::move(agent_path)),
      kill_timer_(host_.strand()) {
  const auto goalie = goalie_unum(team_);
  for (int unum = 1; unum <= team_.players; ++unum) {
    Robot robot;
    robot.info.id = std::string(side_name(side_)) + "-" + std::to_string(unum);
    robot.info.side = side_;
    robot.info.unum = unum;
    robot.info.team = team_.name;
    robot.info.goalie = goalie == unum;
    robot.info.log = host_.match_dir() / (robot.info.id + ".log");
    robots_.push_back(std::move(robot));
  }
}

AgentTeam::~AgentTeam() {
  // The processes' own handlers may outlive us; none of them may outlive
  // the match.
  kill_all();
}

void AgentTeam::start() {
  started_ = true;
  start_next_robot();
}

bool AgentTeam::starting() const { return started_ && next_robot_ < robots_.size(); }

std::string AgentTeam::waiting_for() const {
  if (starting()) {
    return "robot " + robots_[next_robot_].info.id + " did not start playing";
  }
  if (coach_ && !coach_done_) {
    return "the coach of team " + team_.name + " did not choose the player types";
  }
  return {};
}

void AgentTeam::start_next_robot() {
  if (host_.over()) {
    return;
  }
  if (next_robot_ >= robots_.size()) {
    if (team_.coach) {
      start_coach();
    } else {
      host_.team_ready(side_);
    }
    return;
  }
  host_.starting_progress();
  if (auto spawned = spawn_robot(robots_[next_robot_], false); !spawned) {
    host_.fail(spawned.error());
  }
}

std::vector<std::string> AgentTeam::coach_argv() const {
  std::vector<std::string> argv = {agent_path_.string(), "--coach", "--host", host_.host(),
                                   "--port", std::to_string(host_.match().coach_port),
                                   "--team", team_.name};
  if (host_.local_transport()) {
    argv.insert(argv.end(), {"--transport", "local"});
  }
  return argv;
}

void AgentTeam::start_coach() {
  host_.starting_progress();
  ProcessSpec spec;
  spec.argv = coach_argv();
  spec.cwd = host_.match_dir();
  spec.stderr_log = host_.match_dir() / (std::string(side_name(side_)) + "-coach.log");
  auto locked = host_.locked();
  auto process = Process::spawn(
      host_.strand(), std::move(spec),
      [this, locked](std::string_view line) { locked([&] { on_coach_line(line); }); },
      [this, locked](const ExitStatus& status) { locked([&] { on_coach_exit(status); }); });
  if (!process) {
    host_.fail("cannot start the coach of team " + team_.name + ": " + process.error().message);
    return;
  }
  coach_ = *process;
}

void AgentTeam::on_coach_line(std::string_view line) {
  const auto report = nlohmann::json::parse(line, nullptr, false);
  if (!report.is_object() || report.value("type", "") != "coach_types") {
    return;
  }
  coach_reported_ = true;
  // In words, as every event of the log: "player types of HAMR (unum role
  // type): 1 goalie 0, 11 forward 10, …; refused: 3 defender 9
  // (no_such_player)".
  const auto choices = [](const nlohmann::json& list, bool reasons) {
    std::string text;
    for (const auto& choice : list) {
      text += (text.empty() ? "" : ", ") + std::to_string(choice.value("unum", 0)) + " " +
              choice.value("role", "") + " " + std::to_string(choice.value("type", 0));
      if (reasons) {
        text += " (" + choice.value("reason", "") + ")";
      }
    }
    return text;
  };
  std::string text = "player types of " + team_.name + " (unum role type): " +
                     choices(report.value("types", nlohmann::json::array()), false);
  if (const auto refused = report.value("refused", nlohmann::json::array()); !refused.empty()) {
    text += "; refused: " + choices(refused, true);
  }
  host_.log("coach_types", text);
}

void AgentTeam::on_coach_exit(const ExitStatus& status) {
  coach_done_ = true;
  if (!host_.over()) {
    if (status.code == 0 && !status.signal && coach_reported_) {
      host_.team_ready(side_);
    } else {
      host_.fail("the coach of team " + team_.name + " exited before it chose the player types (" +
                 describe_exit(status.code, status.signal) + "; see " +
                 std::string(side_name(side_)) + "-coach.log)");
    }
  }
  host_.processes_changed();
}

std::vector<std::string> AgentTeam::robot_argv(const Robot& robot, bool reconnect) const {
  const int side_offset = side_ == rcss::Side::Left ? 0 : 100;
  std::vector<std::string> argv = {
      agent_path_.string(),
      "--host",
      host_.host(),
      "--port",
      std::to_string(host_.match().player_port),
      "--team",
      team_.name,
      "--arch",
      to_string(team_.architecture),
      "--seed",
      std::to_string(host_.config().seed + side_offset + robot.info.unum)};
  if (host_.local_transport()) {
    argv.insert(argv.end(), {"--transport", "local"});
  }
  if (team_.formation) {
    // From the first decision on: a set_goal line took effect at whichever
    // decision the robot's loop read it before, which timing decided.
    argv.emplace_back("--formation");
    argv.push_back(*team_.formation);
  }
  if (team_.comm_layers) {
    // Talking layers from the first decision on, so that a silent team
    // says, and blocks, nothing at all.
    std::string layers;
    for (const auto& layer : *team_.comm_layers) {
      layers += (layers.empty() ? "" : ",") + layer;
    }
    argv.emplace_back("--comm-layers");
    argv.push_back(layers.empty() ? "none" : layers);
  }
  if (robot.info.goalie) {
    argv.emplace_back("--goalie");
  }
  if (reconnect) {
    argv.emplace_back("--reconnect");
    argv.push_back(std::to_string(robot.info.unum));
  }
  return argv;
}

tl::expected<void, std::string> AgentTeam::spawn_robot(Robot& robot, bool reconnect) {
  const std::size_t index = static_cast<std::size_t>(&robot - robots_.data());
  const int generation = ++robot.generation;
  ProcessSpec spec;
  spec.argv = robot_argv(robot, reconnect);
  spec.cwd = host_.match_dir();
  spec.stderr_log = robot.info.log;
  spec.read_batching = kTelemetryReadBatching;
  spec.batch_scheduling = host_.config().synch_mode;
  auto locked = host_.locked();
  auto process = Process::spawn(
      host_.strand(), std::move(spec),
      [this, locked, index, generation](std::string_view line) {
        // The job handed to `locked` captures one reference, which
        // std::function keeps inline: no allocation per telemetry line.
        const auto deliver = [&] { on_robot_line(index, generation, line); };
        locked([&deliver] { deliver(); });
      },
      [this, locked, index, generation](const ExitStatus& status) {
        locked([&] { on_robot_exit(index, generation, status); });
      });
  if (!process) {
    return tl::unexpected("cannot start " + robot.info.id + ": " + process.error().message);
  }
  robot.process = *process;
  robot.kill_requested = false;
  robot.kill_after_decision = false;
  robot.decided_cycle = -1;
  robot.deferred_control.clear();
  robot.control_after = -1;
  robot.writes_in_flight = 0;
  robot.seen_line = false;
  robot.info.state = RobotState::Starting;
  robot.info.pid = robot.process->pid();
  robot.info.exit.reset();
  robot.info.killed_by_request = false;
  host_.robot_changed(robot.info);
  return {};
}

void AgentTeam::on_robot_line(std::size_t index, int generation, std::string_view line) {
  Robot& robot = robots_[index];
  if (generation != robot.generation) {
    return;
  }
  if (robot.kill_requested && robot.decided_cycle >= robot.kill_cycle) {
    // Killed: its record ends with its decision of the kill's cycle. What
    // it writes before the SIGKILL lands (an exit once the server dropped
    // it and its socket failed) came by timing and is not the match's.
    return;
  }
  const auto cycle = json_int(line, "cycle");
  if (cycle) {
    robot.info.last_cycle = *cycle;
  }
  if (!robot.seen_line) {
    robot.seen_line = true;
    // Checked on the first join only: a reconnected hamr-agent does not
    // learn its number from the server's reply, so its telemetry may name
    // another; the server took it as the unum given with --reconnect.
    const auto unum = json_int(line, "robot");
    if (robot.info.restarts == 0 && unum && *unum != robot.info.unum) {
      host_.fail(robot.info.id + " joined as uniform number " + std::to_string(*unum));
      return;
    }
    robot.info.state = RobotState::Running;
    host_.robot_changed(robot.info);
    if (starting() && index == next_robot_) {
      ++next_robot_;
      start_next_robot();
    }
  }
  host_.telemetry(robot.info.id, line);
  // cycle_stats is the last line of a decision (docs/telemetry.md).
  if (cycle && line.find(R"("event":"cycle_stats")") != std::string_view::npos) {
    robot.decided_cycle = *cycle;
    if (!robot.deferred_control.empty() && robot.decided_cycle >= robot.control_after) {
      deliver_control(index);
    }
    if (robot.kill_after_decision && robot.decided_cycle >= robot.kill_cycle) {
      robot.kill_after_decision = false;
      robot.process->kill();
    }
  }
}

void AgentTeam::on_robot_exit(std::size_t index, int generation, const ExitStatus& status) {
  Robot& robot = robots_[index];
  if (generation != robot.generation) {
    return;
  }
  const bool never_joined = !robot.seen_line;
  // Its control lines go nowhere now: a held match need not wait for them.
  const bool had_controls = controls_pending();
  robot.deferred_control.clear();
  robot.writes_in_flight = 0;
  robot.kill_after_decision = false;
  if (had_controls && !controls_pending()) {
    host_.controls_delivered();
  }
  robot.info.exit = RobotExit{status.code, status.signal,
                              robot.kill_requested ? robot.kill_cycle : host_.match().cycle};
  robot.info.pid.reset();
  robot.info.killed_by_request = robot.kill_requested;
  robot.info.state =
      robot.kill_requested || status.signal ? RobotState::Killed : RobotState::Exited;
  if (never_joined && status.code == kAgentNoConnection && robot.info.restarts > 0 &&
      robot.restart == Robot::Restart::None && !host_.over()) {
    // A reconnect refused: play went on before it arrived. Once more at the
    // next stoppage, not again and again during play.
    defer_restart(robot, kReconnectRefused);
  }
  host_.robot_changed(robot.info);
  if (robot.restart == Robot::Restart::AfterExit && !host_.over()) {
    robot.restart = Robot::Restart::None;
    respawn(index);
  } else if (robot.restart == Robot::Restart::AtStoppage) {
    start_pending_restarts();
  } else if (starting() && index == next_robot_ && never_joined) {
    host_.fail(robot.info.id + " exited before it joined (" +
               describe_exit(status.code, status.signal) + ")");
  }
  host_.processes_changed();
}

void AgentTeam::respawn(std::size_t index) {
  Robot& robot = robots_[index];
  robot.restart_stoppage = host_.stoppages();
  if (auto spawned = spawn_robot(robot, true); !spawned) {
    host_.log("spawn_failed", spawned.error());
  }
}

void AgentTeam::defer_restart(Robot& robot, std::string reason) {
  robot.restart = Robot::Restart::AtStoppage;
  robot.info.restart_pending = std::move(reason);
}

void AgentTeam::start_pending_restarts() {
  // time_over: the robots are leaving, not joining.
  if (host_.over() || host_.play_on() || host_.time_over_seen() ||
      host_.match().status != MatchStatus::Running) {
    return;
  }
  for (std::size_t index = 0; index < robots_.size(); ++index) {
    Robot& robot = robots_[index];
    if (robot.restart != Robot::Restart::AtStoppage ||
        robot.restart_stoppage >= host_.stoppages() ||
        (robot.process && robot.process->running())) {
      continue;
    }
    robot.restart = Robot::Restart::None;
    robot.info.restart_pending.reset();
    respawn(index);
  }
}

void AgentTeam::cancel_restarts() {
  for (Robot& robot : robots_) {
    robot.restart = Robot::Restart::None;
    robot.info.restart_pending.reset();
  }
}

void AgentTeam::on_frame(const Frame& frame) {
  for (const FramePlayer& player : frame.players) {
    if (player.side != side_) {
      continue;
    }
    for (Robot& robot : robots_) {
      if (robot.info.unum == player.unum) {
        robot.info.stamina = player.stamina;
        robot.info.position = FramePosition{player.x, player.y};
      }
    }
  }
  start_pending_restarts();
}

std::vector<RobotInfo> AgentTeam::robots() const {
  std::vector<RobotInfo> result;
  result.reserve(robots_.size());
  for (const Robot& robot : robots_) {
    result.push_back(robot.info);
  }
  return result;
}

std::optional<RobotInfo> AgentTeam::robot(const std::string& robot_id) const {
  const Robot* robot = find(robot_id);
  return robot ? std::optional<RobotInfo>(robot->info) : std::nullopt;
}

AgentTeam::Robot* AgentTeam::find(const std::string& robot_id) {
  for (Robot& robot : robots_) {
    if (robot.info.id == robot_id) {
      return &robot;
    }
  }
  return nullptr;
}

const AgentTeam::Robot* AgentTeam::find(const std::string& robot_id) const {
  for (const Robot& robot : robots_) {
    if (robot.info.id == robot_id) {
      return &robot;
    }
  }
  return nullptr;
}

tl::expected<AgentTeam::Robot*, MatchError> AgentTeam::live_robot(const std::string& robot_id) {
  Robot* robot = find(robot_id);
  if (robot == nullptr) {
    return tl::unexpected(MatchError{MatchError::Code::RobotNotFound, "no robot " + robot_id});
  }
  if (!robot->process || !robot->process->running()) {
    return tl::unexpected(MatchError{MatchError::Code::RobotNotRunning,
                                     "robot " + robot_id + " has no live process (it is " +
                                         to_string(robot->info.state) + ")"});
  }
  return robot;
}

tl::expected<void, MatchError> AgentTeam::takes_control() const { return {}; }

tl::expected<void, MatchError> AgentTeam::send_control(const std::string& robot_id,
                                                       const std::string& line) {
  auto robot = live_robot(robot_id);
  if (!robot) {
    return tl::unexpected(robot.error());
  }
  (*robot)->process->write_line(line);
  return {};
}

tl::expected<int, MatchError> AgentTeam::send_control_side(const std::string& line) {
  // A robot applies control lines just before a decision (docs/telemetry.md).
  // Written only once it has decided the match's cycle, a line takes effect
  // in the next cycle's decision of every robot of the side, whichever of
  // them had decided this one when the line came; a held match is released
  // once the lines are in the pipes (controls_pending), so none decides the
  // next cycle without it.
  const int cycle = host_.match().cycle;
  int reached = 0;
  for (std::size_t index = 0; index < robots_.size(); ++index) {
    Robot& robot = robots_[index];
    if (!robot.process || !robot.process->running() || robot.kill_requested) {
      continue;
    }
    ++reached;
    robot.deferred_control.push_back(line);
    robot.control_after = std::max(robot.control_after, cycle);
    if (robot.decided_cycle >= robot.control_after) {
      deliver_control(index);
    }
  }
  return reached;
}

void AgentTeam::deliver_control(std::size_t index) {
  Robot& robot = robots_[index];
  for (auto& line : std::exchange(robot.deferred_control, {})) {
    robot.process->write_line(std::move(line));
  }
  ++robot.writes_in_flight;
  robot.process->after_writes([this, locked = host_.locked(), index,
                               generation = robot.generation] {
    locked([&] {
      Robot& written = robots_[index];
      if (written.generation != generation || written.writes_in_flight == 0) {
        return;
      }
      --written.writes_in_flight;
      if (!controls_pending()) {
        host_.controls_delivered();
      }
    });
  });
}

bool AgentTeam::controls_pending() const {
  return std::any_of(robots_.begin(), robots_.end(), [](const Robot& robot) {
    return !robot.deferred_control.empty() || robot.writes_in_flight > 0;
  });
}

tl::expected<RobotInfo, MatchError> AgentTeam::kill_robot(const std::string& robot_id) {
  // A robot whose restart waits for a stoppage has no process to kill: the
  // kill is the user's wish that it stay dead, so the restart is dropped.
  if (Robot* robot = find(robot_id); robot && robot->restart == Robot::Restart::AtStoppage) {
    robot->restart = Robot::Restart::None;
    robot->info.restart_pending.reset();
    host_.restart_pending_changed(robot->info);
    return robot->info;
  }
  auto live = live_robot(robot_id);
  if (!live) {
    return tl::unexpected(live.error());
  }
  Robot* robot = *live;
  if (robot->kill_requested) {
    // Asked already; its SIGKILL waits for its decision (below).
    return robot->info;
  }
  robot->kill_requested = true;
  robot->kill_cycle = host_.match().cycle;
  // Off the pitch at once: the server drops its commands of this cycle
  // whether or not they came yet, and sends it no further cycle.
  host_.disconnect_player(robot->info.team, robot->info.unum);
  if (!robot->seen_line || robot->decided_cycle >= robot->kill_cycle) {
    robot->process->kill();
    return robot->info;
  }
  // The server sent it this cycle's (think) before the kill came, so it
  // decides the cycle whatever the timing: the SIGKILL follows the
  // decision's last telemetry line. Killed at once it lost the cycles'
  // lines its telemetry writer had not written yet, as many as the timing
  // made it (docs/bundles.md, Determinism).
  robot->kill_after_decision = true;
  kill_timer_.expires_after(kKillDecisionWait);
  kill_timer_.async_wait([this, locked = host_.locked()](const boost::system::error_code& error) {
    if (error) {
      return;
    }
    locked([&] {
      for (Robot& waiting : robots_) {
        if (waiting.kill_after_decision && waiting.process->running()) {
          waiting.kill_after_decision = false;
          waiting.process->kill();
        }
      }
    });
  });
  return robot->info;
}

tl::expected<RobotInfo, MatchError> AgentTeam::restart_robot(const std::string& robot_id) {
  Robot* robot = find(robot_id);
  if (robot == nullptr) {
    return tl::unexpected(MatchError{MatchError::Code::RobotNotFound, "no robot " + robot_id});
  }
  if (robot->restart != Robot::Restart::None) {
    return tl::unexpected(MatchError{
        MatchError::Code::RestartPending,
        "robot " + robot_id + " already has a restart pending" +
            (robot->info.restart_pending ? " (" + *robot->info.restart_pending + ")" : "")});
  }
  ++robot->info.restarts;
  const bool live = robot->process && robot->process->running();
  if (live) {
    robot->kill_requested = true;
    robot->kill_cycle = host_.match().cycle;
    robot->process->kill();
    host_.disconnect_player(robot->info.team, robot->info.unum);
  }
  if (host_.play_on()) {
    defer_restart(*robot, kRestartAskedDuringPlay);
    host_.restart_pending_changed(robot->info);
  } else if (live) {
    robot->restart = Robot::Restart::AfterExit;
  } else {
    robot->restart = Robot::Restart::Posted;
    const std::size_t index = static_cast<std::size_t>(robot - robots_.data());
    asio::post(host_.strand(), [this, locked = host_.locked(), index] {
      locked([&] {
        Robot& posted = robots_[index];
        if (posted.restart == Robot::Restart::Posted && !host_.over()) {
          posted.restart = Robot::Restart::None;
          respawn(index);
        }
      });
    });
  }
  return robot->info;
}

void AgentTeam::ask_to_leave() {
  const std::string shutdown = nlohmann::json{{"type", "shutdown"}}.dump();
  for (Robot& robot : robots_) {
    if (robot.process && robot.process->running()) {
      robot.process->write_line(shutdown);
    }
  }
}

void AgentTeam::terminate() {
  for (Robot& robot : robots_) {
    if (robot.process && robot.process->running()) {
      robot.process->terminate(host_.grace());
    }
  }
  if (coach_ && coach_->running()) {
    coach_->terminate(host_.grace());
  }
}

void AgentTeam::kill_all() {
  for (Robot& robot : robots_) {
    if (robot.process && robot.process->running()) {
      robot.process->kill();
    }
  }
  if (coach_ && coach_->running()) {
    coach_->kill();
  }
}

std::vector<std::string> AgentTeam::end_silent_robots(int cycle) {
  std::vector<std::string> ended;
  for (Robot& robot : robots_) {
    // last_cycle is the cycle of its latest telemetry line: a robot that
    // plays reports every cycle.
    if (robot.process && robot.process->running() && robot.seen_line &&
        !robot.kill_requested && robot.info.last_cycle <= cycle) {
      robot.process->kill();
      ended.push_back(robot.info.id);
    }
  }
  return ended;
}

bool AgentTeam::alive() const {
  return (coach_ && coach_->running()) ||
         std::any_of(robots_.begin(), robots_.end(), [](const Robot& robot) {
           return robot.process && robot.process->running();
         });
}

}  // namespace hamr::server::match
