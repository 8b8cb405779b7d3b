#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/steady_timer.hpp>

#include "server/match/team_launcher.hpp"
#include "server/supervisor/process.hpp"

namespace hamr::server::match {

// A side of hamr-agent robots, one process per robot: started one by one
// (the goalie, kAgentGoalieUnum, first; each after the previous one sent
// its first telemetry line, so robot `left-N` is uniform number N), with
// their telemetry passed on and control lines written to their stdin. Kill:
// SIGKILL to the robot's group and disconnect_player; restart: a fresh
// hamr-agent with --reconnect UNUM, which the servers refuse during
// play_on, so a restart asked then (or one whose process was refused)
// waits for the next stoppage (a frame in another play mode than play_on),
// at most one process per stoppage. With TeamConfig::coach, once every robot
// is in, `hamr-agent --coach` chooses the team's player types on the
// server's online-coach port; the side is ready when it has reported them
// (its JSON line goes to the event log as coach_types) and exited 0, and
// the match fails when it exits otherwise. See TeamLauncher for the
// threading.
class AgentTeam : public TeamLauncher {
 public:
  AgentTeam(TeamHost& host, rcss::Side side, const TeamConfig& team,
            std::filesystem::path agent_path);
  ~AgentTeam() override;

  void start() override;
  [[nodiscard]] std::string waiting_for() const override;
  void on_frame(const Frame& frame) override;
  [[nodiscard]] std::vector<RobotInfo> robots() const override;
  [[nodiscard]] std::optional<RobotInfo> robot(const std::string& robot_id) const override;
  [[nodiscard]] tl::expected<void, MatchError> takes_control() const override;
  [[nodiscard]] tl::expected<void, MatchError> send_control(const std::string& robot_id,
                                                            const std::string& line) override;
  [[nodiscard]] tl::expected<int, MatchError> send_control_side(const std::string& line) override;
  [[nodiscard]] tl::expected<RobotInfo, MatchError> kill_robot(
      const std::string& robot_id) override;
  [[nodiscard]] tl::expected<RobotInfo, MatchError> restart_robot(
      const std::string& robot_id) override;
  void ask_to_leave() override;
  void terminate() override;
  void kill_all() override;
  void cancel_restarts() override;
  [[nodiscard]] std::vector<std::string> end_silent_robots(int cycle) override;
  [[nodiscard]] bool alive() const override;
  [[nodiscard]] bool controls_pending() const override;

 private:
  struct Robot {
    RobotInfo info;
    std::shared_ptr<supervisor::Process> process;
    // Which spawn of this robot the process is, so late callbacks of a
    // replaced process are told apart.
    int generation = 0;
    bool kill_requested = false;
    // The match's cycle when the kill was asked: a killed robot's exit
    // cycle (the exit itself is seen a few cycles later, or, while the
    // runner holds the match for the kill, after the hold).
    int kill_cycle = 0;
    // Killed, its SIGKILL waiting for its decision of kill_cycle (its
    // cycle_stats line of that cycle, or kill_timer_).
    bool kill_after_decision = false;
    // The cycle of its latest cycle_stats line: the last cycle it decided.
    int decided_cycle = -1;
    // Control lines for it that wait until it has decided cycle
    // control_after (send_control_side), and deliveries whose lines are not
    // all in its pipe yet.
    std::vector<std::string> deferred_control;
    int control_after = -1;
    int writes_in_flight = 0;
    bool seen_line = false;
    // Where a restart_robot() stands until its process is spawned.
    enum class Restart {
      None,
      // Outside play_on, of a live robot: spawn once the old one exited.
      AfterExit,
      // Outside play_on, of a robot without a process: a spawn is posted.
      Posted,
      // Waits for a stoppage (info.restart_pending says why).
      AtStoppage,
    };
    Restart restart = Restart::None;
    // The stoppage (TeamHost::stoppages) in which the last restart's
    // process was spawned: a pending restart spawns once per stoppage.
    int restart_stoppage = -1;
  };

  void start_next_robot();
  // Starts the coach; the side is ready when it exits after its report.
  void start_coach();
  std::vector<std::string> coach_argv() const;
  void on_coach_line(std::string_view line);
  void on_coach_exit(const supervisor::ExitStatus& status);
  tl::expected<void, std::string> spawn_robot(Robot& robot, bool reconnect);
  std::vector<std::string> robot_argv(const Robot& robot, bool reconnect) const;
  void on_robot_line(std::size_t index, int generation, std::string_view line);
  void on_robot_exit(std::size_t index, int generation, const supervisor::ExitStatus& status);
  // Writes the robot's deferred control lines; controls_delivered() once
  // no robot's lines are pending.
  void deliver_control(std::size_t index);
  void respawn(std::size_t index);
  // Spawns the pending restarts that may start now: outside play_on, the old
  // process gone, none spawned yet in this stoppage.
  void start_pending_restarts();
  // Makes the robot's restart wait for the next stoppage, for `reason`.
  void defer_restart(Robot& robot, std::string reason);
  Robot* find(const std::string& robot_id);
  const Robot* find(const std::string& robot_id) const;
  // The robot `robot_id` with a running process; RobotNotRunning (naming
  // its state) otherwise. The robot exists (the runner checked).
  tl::expected<Robot*, MatchError> live_robot(const std::string& robot_id);
  bool starting() const;

  TeamHost& host_;
  const rcss::Side side_;
  const TeamConfig team_;
  const std::filesystem::path agent_path_;
  std::vector<Robot> robots_;
  std::size_t next_robot_ = 0;
  bool started_ = false;
  std::shared_ptr<supervisor::Process> coach_;
  bool coach_reported_ = false;
  bool coach_done_ = false;
  // SIGKILLs the robots whose kill still waits for their decision.
  boost::asio::steady_timer kill_timer_;
};

}  // namespace hamr::server::match
