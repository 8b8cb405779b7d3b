#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>
#include <tl/expected.hpp>

#include "rcss/side.hpp"
#include "server/match/frame.hpp"
#include "server/match/match_config.hpp"
#include "server/match/match_state.hpp"

namespace hamr::server::match {

// Why a runner command was refused. The codes map onto the contract's
// error codes (robot.not_found, match.not_running, robot.not_running,
// robot.restart_pending, team.external, server.busy, internal).
// RobotNotRunning: the match goes on but the robot cannot take the command
// yet or any more (no live process, or the match is still starting its
// robots).
struct MatchError {
  enum class Code {
    RobotNotFound,
    NotRunning,
    RobotNotRunning,
    // A restart of the robot is already pending (robot.restart_pending).
    RestartPending,
    // The robot's team is an external command: the manager cannot restart
    // one of its players or hand it a task (team.external).
    ExternalTeam,
    Busy,
    Internal
  };
  Code code = Code::Internal;
  std::string message;
};

// What the launchers of a match may use of the MatchRunner that owns them.
// Every call is made on the runner's strand with the runner's lock held,
// and every call of a launcher's own methods comes the same way.
class TeamHost {
 public:
  using Strand = boost::asio::strand<boost::asio::io_context::executor_type>;
  // Runs a job with the runner's lock held, or not at all once the runner
  // (and so the launcher) is gone: what process callbacks go through.
  using Locked = std::function<void(const std::function<void()>& job)>;

  virtual ~TeamHost() = default;

  virtual Strand strand() const = 0;
  [[nodiscard]] virtual Locked locked() = 0;
  virtual const MatchConfig& config() const = 0;
  // The match as it stands: ports, cycle, status.
  virtual const MatchInfo& match() const = 0;
  // Where players connect (127.0.0.1, or an external server's host).
  virtual const std::string& host() const = 0;
  // Whether hamr-agent processes (and the runner's monitor and trainer)
  // reach the server by the local transport (AF_UNIX datagrams,
  // docs/simulator.md) instead of UDP: an embedded hamr-sim serves it.
  virtual bool local_transport() const = 0;
  // The match folder: logs and the teams' working directory.
  virtual const std::filesystem::path& match_dir() const = 0;
  // SIGTERM -> SIGKILL grace.
  virtual std::chrono::milliseconds grace() const = 0;
  // The match is over or stopping: no new processes, no commands.
  virtual bool over() const = 0;
  // The last frame was in play_on (the servers refuse reconnects then).
  virtual bool play_on() const = 0;
  // How many times play stopped so far.
  virtual int stoppages() const = 0;
  virtual bool time_over_seen() const = 0;

  // The side made progress while starting: the ready timeout starts over.
  virtual void starting_progress() = 0;
  // Every player of `side` is in: the runner starts the next side or kicks off.
  virtual void team_ready(rcss::Side side) = 0;
  // The match cannot go on (every process is killed).
  virtual void fail(const std::string& why) = 0;
  // A robot's state changed (MatchObserver::on_process).
  virtual void robot_changed(const RobotInfo& robot) = 0;
  // A robot's pending restart began or was dropped (on_restart_pending).
  virtual void restart_pending_changed(const RobotInfo& robot) = 0;
  // One telemetry line of a robot (on_telemetry).
  virtual void telemetry(const std::string& robot_id, std::string_view line) = 0;
  // A runner event for the event log (on_log).
  virtual void log(std::string kind, std::string text) = 0;
  // `(disconnect_player TEAM UNUM)` to the server's trainer port; nothing
  // for a server that has no such command (server_disconnects_players).
  virtual void disconnect_player(const std::string& team, int unum) = 0;
  // Whether the trainer can take a player off: hamr-sim can; rcssserver
  // has no disconnect_player (docs/rcssserver.md), so only a player whose
  // own process ends leaves its pitch.
  virtual bool server_disconnects_players() const = 0;
  // A process of the side ended: the runner checks whether the match ended.
  virtual void processes_changed() = 0;
  // Every control line the side was given is in its robots' pipes
  // (TeamLauncher::controls_pending turned false).
  virtual void controls_delivered() = 0;
};

// One side of a match: how its players are started, followed, commanded and
// stopped. Two kinds: AgentTeam (one hamr-agent per robot, with telemetry
// and control lines) and CommandTeam (an external team's one command,
// followed through the monitor's frames). Owned by the MatchRunner; every
// method runs on its strand with its lock held (see TeamHost). Robot ids
// are "<side>-<unum>".
class TeamLauncher {
 public:
  virtual ~TeamLauncher() = default;

  // Puts the side's players on the pitch: TeamHost::team_ready once they
  // are all in, TeamHost::fail when they cannot be.
  virtual void start() = 0;
  // While starting: what the side still waits for, for the ready timeout's
  // failure ("robot left-3 did not start playing").
  [[nodiscard]] virtual std::string waiting_for() const = 0;
  // Every monitor frame, in order.
  virtual void on_frame(const Frame& frame) = 0;

  [[nodiscard]] virtual std::vector<RobotInfo> robots() const = 0;
  [[nodiscard]] virtual std::optional<RobotInfo> robot(const std::string& robot_id) const = 0;

  // Whether the side takes control lines (tasks, goals); ExternalTeam with
  // the reason when it does not.
  [[nodiscard]] virtual tl::expected<void, MatchError> takes_control() const = 0;
  // Writes one control line to a live robot / to every live robot (how many).
  [[nodiscard]] virtual tl::expected<void, MatchError> send_control(const std::string& robot_id,
                                                                    const std::string& line) = 0;
  [[nodiscard]] virtual tl::expected<int, MatchError> send_control_side(
      const std::string& line) = 0;
  // Takes a live robot off the pitch for good, recorded as killed on
  // request; RobotNotRunning when it is not on the pitch.
  [[nodiscard]] virtual tl::expected<RobotInfo, MatchError> kill_robot(
      const std::string& robot_id) = 0;
  // Puts a fresh player in the robot's place (MatchRunner::restart_robot).
  [[nodiscard]] virtual tl::expected<RobotInfo, MatchError> restart_robot(
      const std::string& robot_id) = 0;

  // A stop was asked: tells the players to leave (they may ignore it).
  virtual void ask_to_leave() = 0;
  // SIGTERM to every process of the side, SIGKILL after the grace.
  virtual void terminate() = 0;
  // SIGKILL to every process of the side now.
  virtual void kill_all() = 0;
  // Drops every restart that has not started (the match ends).
  virtual void cancel_restarts() = 0;
  // The server has waited in vain for someone's (done) since `cycle`
  // (rcssserver in synch mode: 1.25 s a cycle, docs/rcssserver.md): ends the
  // side's robots that have said nothing after that cycle, a hung process,
  // and returns their ids. AgentTeam: SIGKILL, recorded as killed but not on
  // request; CommandTeam: none (it cannot tell which of its players is
  // silent, nor end one alone).
  [[nodiscard]] virtual std::vector<std::string> end_silent_robots(int cycle) = 0;
  // Some process of the side still runs.
  [[nodiscard]] virtual bool alive() const = 0;
  // Control lines of send_control_side() wait for a robot's decision of the
  // match's cycle or are not in its pipe yet: a held match waits for them
  // before it goes on (MatchRunner::release_hold).
  [[nodiscard]] virtual bool controls_pending() const = 0;
};

// "exit code 3" / "killed by signal 9".
std::string describe_exit(std::optional<int> code, std::optional<int> signal);

}  // namespace hamr::server::match
