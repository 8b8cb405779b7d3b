#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <tl/expected.hpp>

#include "server/match/frame.hpp"
#include "server/match/match_config.hpp"
#include "server/match/match_observer.hpp"
#include "server/match/match_state.hpp"
#include "server/match/monitor_client.hpp"
#include "server/match/team_launcher.hpp"
#include "server/match/trainer_client.hpp"
#include "server/rcssserver/rcssserver_report.hpp"
#include "server/supervisor/port_pool.hpp"
#include "server/supervisor/process.hpp"

namespace hamr::server::match {

// Where the runner finds its programs and puts its files.
struct RunnerOptions {
  std::filesystem::path sim_path;    // hamr-sim (embedded kind)
  std::filesystem::path agent_path;  // hamr-agent
  // The match directory: game logs, result JSON, <robot id>.log stderr logs
  // and server.log. Created by start().
  std::filesystem::path match_dir;
  // How long the server may take to become ready, and each robot to send
  // its first telemetry line, before the match fails.
  std::chrono::milliseconds ready_timeout{20000};
  // SIGTERM -> SIGKILL grace for stop() and for robots left after the
  // server ended.
  std::chrono::milliseconds grace{2000};
  // libhamr-loopback-bind.so, preloaded into an rcssserver so that it
  // answers on loopback only (docs/rcssserver.md). An rcssserver match
  // fails to start when it is not there.
  std::filesystem::path loopback_bind;
};

// One match's life on the io_context: leases ports, starts the server
// (hamr-sim or rcssserver; none for an external server), waits until it is
// ready, connects a monitor and a trainer, puts the left side's players on
// the pitch, then the right side's, each through its TeamLauncher (AgentTeam
// for hamr-agent robots, CommandTeam for an external team's command), kicks
// off once everyone is in (a synchronous hamr-sim match: hamr-sim itself,
// 50 stopped cycles after the last join, kick_off_hold();
// else the trainer's `(start)` at once), and follows the
// match to its end: finished (the server exited after time_over and every
// player is gone — hamr-agent robots leave by themselves once they read
// time_over, an external team's are terminated; score from hamr-sim's
// result line or the last frame), failed (the server died otherwise, or
// something could not start: every process is killed) or stopped (stop()).
// Commands go to the robot's side: control lines, kill (recorded as
// requested), restart.
//
// Ownership: create() returns a shared_ptr; the processes and clients it
// owns die with it (their groups are killed). The PortPool must outlive it.
//
// Thread-safety: all I/O handlers and observer calls run on the runner's own
// strand. The public methods are safe from any thread (a mutex guards the
// state they read or change; observer calls are posted, never made under it).
class MatchRunner : public std::enable_shared_from_this<MatchRunner>, private TeamHost {
 public:
  using Executor = boost::asio::strand<boost::asio::io_context::executor_type>;

  static std::shared_ptr<MatchRunner> create(boost::asio::io_context& io, long long id,
                                             MatchConfig config, RunnerOptions options,
                                             supervisor::PortPool* ports,
                                             std::shared_ptr<MatchObserver> observer);
  ~MatchRunner();
  MatchRunner(const MatchRunner&) = delete;
  MatchRunner& operator=(const MatchRunner&) = delete;

  // Starts the match. Fails at once (status failed) with Busy when no port
  // block is free, Internal when the match directory cannot be made; later
  // failures are reported through the observer and the status.
  [[nodiscard]] tl::expected<void, MatchError> start();

  long long id() const { return id_; }
  const MatchConfig& config() const override { return config_; }
  MatchInfo info() const;
  std::vector<RobotInfo> robots() const;
  [[nodiscard]] tl::expected<RobotInfo, MatchError> robot(const std::string& robot_id) const;

  // Whether `side` takes control lines (tasks, goals): ExternalTeam with
  // the reason for an external team.
  [[nodiscard]] tl::expected<void, MatchError> takes_control(rcss::Side side) const;
  // Writes one control line (a JSON object, no newline) to a live robot.
  [[nodiscard]] tl::expected<void, MatchError> send_control(const std::string& robot_id,
                                                            const std::string& line);
  // Writes it to every live robot of `side`; returns how many got it.
  [[nodiscard]] tl::expected<int, MatchError> send_control_side(rcss::Side side,
                                                                const std::string& line);
  // Takes the robot off the pitch: a hamr-agent robot's process group gets
  // SIGKILL, and the server `(disconnect_player TEAM UNUM)` (all an external
  // team's robot gets); the exit is recorded as killed_by_request. NotRunning
  // when the match is over, RobotNotRunning when the robot has no live
  // process (still starting, or already exited).
  [[nodiscard]] tl::expected<RobotInfo, MatchError> kill_robot(const std::string& robot_id);
  // Starts a fresh hamr-agent that reconnects as that robot's unum (the old
  // one is killed first if it still runs). The servers refuse a reconnect
  // during play_on, so a restart asked then (or one whose process was
  // refused) is pending: RobotInfo::restart_pending says why, and one
  // process is started at the next stoppage (a frame in another play mode
  // than play_on), at most one per stoppage. NotRunning when the match is
  // over, RobotNotRunning while the match is still starting its robots,
  // RestartPending while an earlier restart has not started its process,
  // ExternalTeam for a robot of an external team.
  [[nodiscard]] tl::expected<RobotInfo, MatchError> restart_robot(const std::string& robot_id);
  // Holds a synchronous hamr-sim match at each of `cycles` (ascending)
  // until release_hold() says that cycle's actions are done, so that what
  // is done meanwhile through this runner (a control line, a kill's
  // disconnect) is in the game at exactly that cycle: the trainer's eye is
  // on (the simulator then waits for its (done) each cycle), it answers
  // each (think) at once, except from the cycle of a hold on, until the
  // hold is released; after the last hold its eye goes off again. A hold
  // not released within server::synch_timeout_ms (10 s here unless the
  // match's options say otherwise) lets the match go on. Other kinds and
  // asynchronous matches ignore it. Call before start().
  void hold_at(std::vector<int> cycles);
  // The actions of the hold at `cycle` (and of every earlier one) are done:
  // the simulator may step past it. Thread-safe; a cycle no hold is at, or
  // a release before the hold began, is fine.
  void release_hold(int cycle);
  // Sends shutdown to every robot, terminates the server and the robots;
  // the status becomes stopped once every process is gone (until then it
  // stays starting/running, and commands are refused as NotRunning). No-op
  // once the match is over or stopping.
  void stop();

  // True when the status is final and every process is gone.
  bool done() const;
  // Calls `handler` (on the runner's strand) once done() holds; at once
  // (posted) when it already does.
  void when_done(std::function<void()> handler);

  struct Token {};
  MatchRunner(Token, boost::asio::io_context& io, long long id, MatchConfig config,
              RunnerOptions options, supervisor::PortPool* ports,
              std::shared_ptr<MatchObserver> observer);

 private:
  // All private functions run on the strand with mutex_ held unless noted.
  void begin();
  tl::expected<void, std::string> spawn_server();
  void on_server_line(std::string_view line);
  void on_server_exit(const supervisor::ExitStatus& status);
  void server_ready();
  void on_monitor_connect(const std::string& error);
  // How the trainer's init ended: a failure (refused, or no answer within
  // the ready timeout) fails the match.
  void on_trainer_connect(const std::string& error);
  void on_frame(const Frame& frame);
  // A datagram from the trainer port after the init: see_global's time and
  // (think) serve the holds, the rest goes to the event log.
  void on_trainer_reply(const std::string& reply);
  // Answers the trainer's (think) of trainer_cycle_: (done), unless a hold
  // not yet released is at or before that cycle.
  void answer_think();
  // A synchronous hamr-sim match, of hamr-agent robots or external teams:
  // hamr-sim is told how many players to expect and kicks off by itself
  // 50 stopped cycles after the last join; the trainer's eye is on from the
  // start, and the step after the one every player joined before (the
  // trainer's (think) number left + right players) waits until every side
  // is ready (TeamHost::team_ready: a hamr-agent team's coach too, an
  // external team once frames show its players), so what a side does
  // before it is ready lands before the same step however long it takes.
  // The eye goes off after that unless a hold_at() cycle is still to come.
  bool kick_off_hold() const;
  // After the server's exit at time_over: the robots' leave-taking.
  void end_after_time_over();
  // The trainer's (think) is to wait for the sides (kick_off_hold).
  bool holding_for_sides() const;
  // (Re)starts the ready timeout: on_ready_timeout() after options_.ready_timeout.
  void arm_ready_timer();
  void on_ready_timeout(const boost::system::error_code& error);
  // Every player of both sides is in: the match runs, and the kick-off
  // follows kick_off_wait stopped cycles later.
  void all_robots_in();
  // The trainer's `(start)`: the kick-off without the kick-off hold.
  void send_start();
  // The stopped cycles between every player's join and the kick-off: the
  // match's server::kick_off_wait if it sets one, else kKickOffWait.
  [[nodiscard]] int kick_off_wait() const;
  // The left side starts once the monitor and the trainer are connected,
  // so that no step of the server passes before (the trainer's eye, holds).
  void start_left_when_clients_in();
  void finish(MatchStatus status);
  void terminate_robots();
  void set_status(MatchStatus status);
  void check_done();
  std::vector<std::string> server_argv() const;
  // One line of an rcssserver's stdout or stderr (docs/rcssserver.md):
  // missed cycles, giving up on silent clients, its seed.
  void on_rcssserver_line(std::string_view line);
  TeamLauncher& launcher(rcss::Side side) const;
  // The launcher of robot `robot_id` while the match takes commands;
  // RobotNotFound for an unknown id, NotRunning once over() holds.
  tl::expected<TeamLauncher*, MatchError> commandable(const std::string& robot_id);
  // The status is finished, failed, aborted or stopped.
  bool final_status() const;
  // The NotRunning refusal of a command once over() holds, naming the status.
  MatchError not_running() const;
  bool server_alive() const;
  bool any_team_alive() const;

  // TeamHost, for the launchers (on the strand, mutex_ held).
  Strand strand() const override { return strand_; }
  Locked locked() override;
  const MatchInfo& match() const override { return info_; }
  const std::string& host() const override { return host_; }
  bool local_transport() const override;
  const std::filesystem::path& match_dir() const override { return options_.match_dir; }
  std::chrono::milliseconds grace() const override { return options_.grace; }
  // final_status() or a stop is under way: no new processes, no commands.
  bool over() const override;
  bool play_on() const override { return play_on_; }
  int stoppages() const override { return stoppages_; }
  bool time_over_seen() const override { return time_over_seen_; }
  void starting_progress() override { arm_ready_timer(); }
  void team_ready(rcss::Side side) override;
  void fail(const std::string& why) override;
  void robot_changed(const RobotInfo& robot) override;
  void restart_pending_changed(const RobotInfo& robot) override;
  void telemetry(const std::string& robot_id, std::string_view line) override;
  void log(std::string kind, std::string text) override;
  void disconnect_player(const std::string& team, int unum) override;
  bool server_disconnects_players() const override;
  void processes_changed() override;
  void controls_delivered() override;

  // Observer calls, posted to the strand so they never run under mutex_.
  void notify_status();
  // Telemetry lines reach the observer in batches, one post for the lines
  // that came since the last observer call was posted (a pipe read brings
  // dozens), not one post and copy per line. Every other observer post
  // closes the open batch first, so the observer hears everything in the
  // order it happened.
  void close_telemetry_batch();

  Executor strand_;
  const long long id_;
  const MatchConfig config_;
  const RunnerOptions options_;
  supervisor::PortPool* ports_;
  std::shared_ptr<MatchObserver> observer_;
  // (robot id, line) of a telemetry batch.
  using TelemetryLine = std::pair<std::string, std::string>;
  // The batch posted and not yet delivered, which new lines join (mutex_).
  std::shared_ptr<std::vector<TelemetryLine>> telemetry_batch_;

  mutable std::mutex mutex_;
  MatchInfo info_;
  std::optional<supervisor::PortLease> lease_;
  std::string host_;
  std::shared_ptr<supervisor::Process> server_;
  bool server_exited_ = false;
  std::shared_ptr<MonitorClient> monitor_;
  std::shared_ptr<TrainerClient> trainer_;
  // The left side's and the right side's players.
  std::unique_ptr<TeamLauncher> left_;
  std::unique_ptr<TeamLauncher> right_;
  // The side being put on the pitch while starting.
  std::optional<rcss::Side> starting_side_;
  bool monitor_connected_ = false;
  bool trainer_connected_ = false;
  bool time_over_seen_ = false;
  bool result_seen_ = false;
  // rcssserver's missed cycles in a row, and whether it said it quits
  // because clients were silent.
  rcssserver::MissedCycleRun missed_cycles_;
  bool rcssserver_gave_up_ = false;
  // What rcssserver said against its command line ("'server' has no
  // parameter called 'x'"), the last one: why it exits at once.
  std::optional<std::string> rcssserver_option_error_;
  bool stop_requested_ = false;
  // The last frame's play mode was play_on (reconnects are refused).
  bool play_on_ = false;
  // How many times play stopped (play_on -> another mode) so far.
  int stoppages_ = 0;
  // hold_at()'s cycles; released_through_: the last release_hold() cycle;
  // trainer_cycle_: the time of the trainer's last see_global; a (think) is
  // unanswered while awaiting_release_; the trainer's eye is on while
  // trainer_eye_.
  std::vector<int> hold_cycles_;
  int released_through_ = -1;
  int trainer_cycle_ = -1;
  bool awaiting_release_ = false;
  // A released hold's (done) waits until the teams' control lines are in
  // the robots' pipes (TeamLauncher::controls_pending).
  bool deliver_before_done_ = false;
  bool trainer_eye_ = false;
  // (think)s the trainer got so far; every side is ready (all_robots_in).
  int trainer_thinks_ = 0;
  bool all_in_ = false;
  // The server's frames (one a step, stopped steps too) still to come
  // before the trainer's `(start)` (every server but hamr-sim under the
  // kick-off hold); 0 when none is pending.
  int start_after_frames_ = 0;
  boost::asio::steady_timer ready_timer_;
  // The server ended at time_over: the match finishes once its robots are
  // gone (end_after_time_over); end_timer_ sends SIGTERM to the ones that
  // do not leave by themselves.
  bool ending_ = false;
  boost::asio::steady_timer end_timer_;
  std::vector<std::function<void()>> done_handlers_;
};

}  // namespace hamr::server::match
