#pragma once

#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/steady_timer.hpp>

#include "server/match/team_launcher.hpp"
#include "server/supervisor/process.hpp"

namespace hamr::server::match {

// An external team (HELIOS base's start.sh, any script that starts its
// players): its TeamCommand runs once, placeholders expanded, in its own
// process group (the supervisor's Process: parent-death signal on the
// command itself), stdout and stderr straight to `<side>-team.log` in the
// match folder (no pipe: ProcessSpec::stdout_to_log). It has no telemetry:
// the side is ready when a monitor frame shows `players` players of its
// side, and its robots' state, position, stamina
// and goalie flag come from the frames. A kill is the trainer's
// disconnect_player (the robot is killed once a frame no longer shows it);
// restarts, tasks and control lines are refused (ExternalTeam).
//
// Scripts like start.sh put their players in the background and exit: the
// team lives as long as its process group does. The manager becomes a child
// subreaper (PR_SET_CHILD_SUBREAPER) so those orphaned players are its
// children, reaped here once the command exited. The command failing
// (an exec error, a non-zero exit, or its group gone) before its players
// are on the pitch fails the match with the reason. At the end the whole
// group is terminated. See TeamLauncher for the threading.
class CommandTeam : public TeamLauncher {
 public:
  CommandTeam(TeamHost& host, rcss::Side side, const TeamConfig& team);
  ~CommandTeam() override;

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
  // An external team reads no control lines.
  [[nodiscard]] bool controls_pending() const override { return false; }

  // The command's argv, cwd and environment with the match's values in.
  [[nodiscard]] supervisor::ProcessSpec process_spec() const;

 private:
  struct Robot {
    RobotInfo info;
    bool kill_requested = false;
  };

  void on_exit(const supervisor::ExitStatus& status);
  // After the command exited: reaps the group's members that are our
  // children and checks, every kGroupPoll, whether any member is left.
  void watch_group();
  void on_group_gone();
  // SIGNAL to the whole group while it may exist.
  void signal_group(int signal);
  MatchError external(const std::string& what) const;
  Robot* find(const std::string& robot_id);
  const Robot* find(const std::string& robot_id) const;

  TeamHost& host_;
  const rcss::Side side_;
  const TeamConfig team_;
  const std::filesystem::path log_;
  std::vector<Robot> robots_;
  std::shared_ptr<supervisor::Process> process_;
  pid_t group_ = 0;
  bool started_ = false;
  bool ready_ = false;
  // The most players a frame showed before the side was ready.
  int on_pitch_while_starting_ = 0;
  bool command_exited_ = false;
  bool group_gone_ = false;
  boost::asio::steady_timer group_timer_;
  boost::asio::steady_timer kill_timer_;
};

}  // namespace hamr::server::match
