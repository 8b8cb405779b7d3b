#include "server/match/command_team.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>

#include "server/match/command_placeholders.hpp"

namespace hamr::server::match {

using supervisor::ExitStatus;
using supervisor::Process;
using supervisor::ProcessSpec;

namespace {

// How often the group of a command that exited is looked at.
constexpr std::chrono::milliseconds kGroupPoll{100};

}  // namespace

CommandTeam::CommandTeam(TeamHost& host, rcss::Side side, const TeamConfig& team)
    : host_(host),
      side_(side),
      team_(team),
      log_(host.match_dir() / (std::string(side_name(side)) + "-team.log")),
      group_timer_(host.strand()),
      kill_timer_(host.strand()) {
  for (int unum = 1; unum <= team_.players; ++unum) {
    Robot robot;
    robot.info.id = std::string(side_name(side_)) + "-" + std::to_string(unum);
    robot.info.side = side_;
    robot.info.unum = unum;
    robot.info.team = team_.name;
    robot.info.log = log_;
    robots_.push_back(std::move(robot));
  }
}

CommandTeam::~CommandTeam() { kill_all(); }

ProcessSpec CommandTeam::process_spec() const {
  const MatchInfo& match = host_.match();
  const PlaceholderValues values{host_.host(),
                                 std::to_string(match.player_port),
                                 std::to_string(match.trainer_port),
                                 std::to_string(match.coach_port),
                                 team_.name,
                                 host_.match_dir().string()};
  ProcessSpec spec;
  for (const auto& arg : team_.command->argv) {
    spec.argv.push_back(expand_placeholders(arg, values));
  }
  spec.cwd = team_.command->cwd.empty()
                 ? host_.match_dir()
                 : std::filesystem::path(expand_placeholders(team_.command->cwd, values));
  for (const auto& [name, value] : team_.command->env) {
    spec.env.emplace_back(name, expand_placeholders(value, values));
  }
  spec.stderr_log = log_;
  // Its players outlive it and print on stdout for the whole match (HELIOS
  // base's librcsc players and coach do): a pipe the manager stops reading
  // at the command's exit would kill each with SIGPIPE at its next line.
  spec.stdout_to_log = true;
  return spec;
}

void CommandTeam::start() {
  started_ = true;
  if (host_.over()) {
    return;
  }
  // Players a script puts in the background outlive it as orphans: as a
  // subreaper the manager inherits them, so they can be reaped and their
  // group seen empty (watch_group).
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  host_.starting_progress();
  auto locked = host_.locked();
  auto process = Process::spawn(
      host_.strand(), process_spec(),
      // Its output is in the log (copy_stdout_to_log); there is no telemetry.
      [](std::string_view) {},
      [this, locked](const ExitStatus& status) { locked([&] { on_exit(status); }); });
  if (!process) {
    host_.fail("cannot start team " + team_.name + " (" + team_.command->argv.front() +
               "): " + process.error().message);
    return;
  }
  process_ = *process;
  group_ = process_->pid();
  for (Robot& robot : robots_) {
    robot.info.pid = group_;
  }
  host_.log("team_started", team_.name + ": pid " + std::to_string(group_) + ", log " +
                                log_.filename().string());
}

std::string CommandTeam::waiting_for() const {
  if (!started_ || ready_) {
    return {};
  }
  const auto on_pitch = std::count_if(robots_.begin(), robots_.end(), [](const Robot& robot) {
    return robot.info.state == RobotState::Running;
  });
  return "team " + team_.name + " put " + std::to_string(on_pitch) + " of its " +
         std::to_string(team_.players) + " players on the pitch (see " +
         log_.filename().string() + ")";
}

void CommandTeam::on_exit(const ExitStatus& status) {
  command_exited_ = true;
  const std::string how = describe_exit(status.code, status.signal);
  host_.log("team_command_exited", team_.name + ": " + how);
  if (!ready_ && !host_.over() && (status.signal || status.code.value_or(0) != 0)) {
    host_.fail("team " + team_.name + "'s command exited before its players were on the pitch (" +
               how + "; see " + log_.filename().string() + ")");
  }
  watch_group();
}

void CommandTeam::watch_group() {
  // The command's own exit was reported (its pidfd reaped it), so waiting
  // on the group can only take orphans handed to us as their subreaper.
  int ignored = 0;
  while (::waitpid(-group_, &ignored, WNOHANG) > 0) {
  }
  if (::kill(-group_, 0) != 0 && errno == ESRCH) {
    on_group_gone();
    return;
  }
  group_timer_.expires_after(kGroupPoll);
  group_timer_.async_wait([this, locked = host_.locked()](const boost::system::error_code& error) {
    if (!error) {
      locked([&] { watch_group(); });
    }
  });
}

void CommandTeam::on_group_gone() {
  group_gone_ = true;
  kill_timer_.cancel();
  const int cycle = host_.match().cycle;
  for (Robot& robot : robots_) {
    if (robot.info.state == RobotState::Starting || robot.info.state == RobotState::Running) {
      robot.info.state = robot.kill_requested ? RobotState::Killed : RobotState::Exited;
      robot.info.killed_by_request = robot.kill_requested;
      robot.info.exit = RobotExit{std::nullopt, std::nullopt, cycle};
      host_.robot_changed(robot.info);
    }
  }
  if (!ready_ && !host_.over()) {
    host_.fail("team " + team_.name + " left no process running before its players were on " +
               "the pitch (see " + log_.filename().string() + ")");
  }
  host_.processes_changed();
}

void CommandTeam::on_frame(const Frame& frame) {
  int on_pitch = 0;
  for (Robot& robot : robots_) {
    const auto shown = std::find_if(frame.players.begin(), frame.players.end(),
                                    [&](const FramePlayer& player) {
                                      return player.side == side_ &&
                                             player.unum == robot.info.unum;
                                    });
    RobotInfo& info = robot.info;
    if (shown != frame.players.end()) {
      ++on_pitch;
      info.position = FramePosition{shown->x, shown->y};
      info.stamina = shown->stamina;
      info.goalie = shown->goalie;
      info.last_cycle = frame.cycle;
      if (info.state == RobotState::Starting && !robot.kill_requested) {
        info.state = RobotState::Running;
        host_.robot_changed(info);
      }
    } else if (info.state == RobotState::Running) {
      // Off the pitch: disconnected by a kill, or the player left.
      info.state = robot.kill_requested ? RobotState::Killed : RobotState::Exited;
      info.killed_by_request = robot.kill_requested;
      info.exit = RobotExit{std::nullopt, std::nullopt, frame.cycle};
      host_.robot_changed(info);
    }
  }
  if (!started_ || ready_ || host_.over()) {
    return;
  }
  if (on_pitch >= team_.players) {
    ready_ = true;
    host_.team_ready(side_);
  } else if (on_pitch > on_pitch_while_starting_) {
    // Players are still coming (start.sh starts them one by one): the
    // ready timeout is for the next one, as for hamr-agent robots.
    on_pitch_while_starting_ = on_pitch;
    host_.starting_progress();
  }
}

std::vector<RobotInfo> CommandTeam::robots() const {
  std::vector<RobotInfo> result;
  result.reserve(robots_.size());
  for (const Robot& robot : robots_) {
    result.push_back(robot.info);
  }
  return result;
}

CommandTeam::Robot* CommandTeam::find(const std::string& robot_id) {
  for (Robot& robot : robots_) {
    if (robot.info.id == robot_id) {
      return &robot;
    }
  }
  return nullptr;
}

const CommandTeam::Robot* CommandTeam::find(const std::string& robot_id) const {
  for (const Robot& robot : robots_) {
    if (robot.info.id == robot_id) {
      return &robot;
    }
  }
  return nullptr;
}

std::optional<RobotInfo> CommandTeam::robot(const std::string& robot_id) const {
  const Robot* robot = find(robot_id);
  return robot ? std::optional<RobotInfo>(robot->info) : std::nullopt;
}

MatchError CommandTeam::external(const std::string& what) const {
  return MatchError{MatchError::Code::ExternalTeam,
                    "team " + team_.name + " is an external command (" +
                        (team_.command->registered_as.empty()
                             ? team_.command->argv.front()
                             : "teams file entry " + team_.command->registered_as) +
                        "): " + what};
}

tl::expected<void, MatchError> CommandTeam::takes_control() const {
  return tl::unexpected(
      external("it takes no tasks or goals (only hamr-agent robots read control lines)"));
}

tl::expected<void, MatchError> CommandTeam::send_control(const std::string&, const std::string&) {
  return takes_control();
}

tl::expected<int, MatchError> CommandTeam::send_control_side(const std::string&) {
  return tl::unexpected(takes_control().error());
}

tl::expected<RobotInfo, MatchError> CommandTeam::kill_robot(const std::string& robot_id) {
  Robot* robot = find(robot_id);
  if (robot == nullptr) {
    return tl::unexpected(MatchError{MatchError::Code::RobotNotFound, "no robot " + robot_id});
  }
  if (robot->info.state != RobotState::Running || robot->kill_requested) {
    return tl::unexpected(MatchError{
        MatchError::Code::RobotNotRunning,
        "robot " + robot_id + " is not on the pitch (it is " +
            std::string(robot->kill_requested ? "being killed" : to_string(robot->info.state)) +
            ")"});
  }
  if (!host_.server_disconnects_players()) {
    return tl::unexpected(external(
        "on rcssserver, which has no disconnect_player, its players cannot be killed one by one"));
  }
  robot->kill_requested = true;
  host_.disconnect_player(team_.name, robot->info.unum);
  return robot->info;
}

tl::expected<RobotInfo, MatchError> CommandTeam::restart_robot(const std::string&) {
  return tl::unexpected(external("its players cannot be restarted one by one"));
}

void CommandTeam::ask_to_leave() {
  // An external team reads no control lines: it leaves when the server goes
  // (terminate follows).
}

void CommandTeam::signal_group(int signal) {
  if (group_ != 0 && !group_gone_) {
    ::kill(-group_, signal);
  }
}

void CommandTeam::terminate() {
  signal_group(SIGTERM);
  kill_timer_.expires_after(host_.grace());
  kill_timer_.async_wait([this, locked = host_.locked()](const boost::system::error_code& error) {
    if (!error) {
      locked([&] { signal_group(SIGKILL); });
    }
  });
}

void CommandTeam::kill_all() { signal_group(SIGKILL); }

void CommandTeam::cancel_restarts() {}

std::vector<std::string> CommandTeam::end_silent_robots(int) { return {}; }

bool CommandTeam::alive() const {
  return process_ && (process_->running() || !group_gone_);
}

}  // namespace hamr::server::match
