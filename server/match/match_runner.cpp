#include "server/match/match_runner.hpp"

#include "server/match/agent_team.hpp"
#include "server/match/command_team.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <system_error>
#include <utility>

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>

#include "rcss/params/param_value.hpp"
#include "server/rcssserver/rcssserver_launch.hpp"

namespace hamr::server::match {

namespace asio = boost::asio;
using supervisor::ExitStatus;
using supervisor::Process;
using supervisor::ProcessSpec;

namespace {

// How often the monitor and trainer repeat their init until answered.
constexpr std::chrono::milliseconds kClientRetry{100};
// rcssserver's cycles missed in a row after which the runner says a client
// is silent (docs/rcssserver.md): one slow cycle now and then is load, three
// in a row (3.75 s) are a client that stopped; rcssserver quits after 20.
constexpr int kSilentClientCycles = 3;
// Stopped cycles (before_kick_off, TIME 0) between the moment every player
// of both sides is in and the kick-off, unless the match's options set
// server::kick_off_wait: the players' (move)s and an online coach's player
// types (HELIOS base's coach substitutes after more than 10) need them.
constexpr int kKickOffWait = 50;
// How long hamr-agent robots may take to leave by themselves after the
// server ended at time_over (they read its last messages first) before
// they get SIGTERM: far beyond a robot's exit, even on a loaded machine.
constexpr std::chrono::seconds kLeaveAfterTimeOver{10};

// The RobotNotFound refusal of `robot_id`.
MatchError robot_not_found(const std::string& robot_id) {
  return MatchError{MatchError::Code::RobotNotFound, "no robot " + robot_id};
}

std::unique_ptr<TeamLauncher> make_launcher(TeamHost& host, rcss::Side side,
                                            const TeamConfig& team,
                                            const std::filesystem::path& agent_path) {
  if (team.command) {
    return std::make_unique<CommandTeam>(host, side, team);
  }
  return std::make_unique<AgentTeam>(host, side, team, agent_path);
}

}  // namespace

std::shared_ptr<MatchRunner> MatchRunner::create(asio::io_context& io, long long id,
                                                 MatchConfig config, RunnerOptions options,
                                                 supervisor::PortPool* ports,
                                                 std::shared_ptr<MatchObserver> observer) {
  return std::make_shared<MatchRunner>(Token{}, io, id, std::move(config), std::move(options),
                                       ports, std::move(observer));
}

MatchRunner::MatchRunner(Token, asio::io_context& io, long long id, MatchConfig config,
                         RunnerOptions options, supervisor::PortPool* ports,
                         std::shared_ptr<MatchObserver> observer)
    : strand_(asio::make_strand(io)),
      id_(id),
      config_(std::move(config)),
      options_(std::move(options)),
      ports_(ports),
      observer_(std::move(observer)),
      missed_cycles_(kSilentClientCycles),
      ready_timer_(strand_),
      end_timer_(strand_) {
  info_.id = id_;
  if (server_takes_seed(config_.kind)) {
    info_.seed = config_.seed;
  }
  left_ = make_launcher(*this, rcss::Side::Left, config_.left, options_.agent_path);
  right_ = make_launcher(*this, rcss::Side::Right, config_.right, options_.agent_path);
}

MatchRunner::~MatchRunner() {
  // The processes' own handlers may outlive us; none of them may outlive
  // the match (the launchers kill theirs as they go).
  left_.reset();
  right_.reset();
  if (server_ && server_->running()) {
    server_->kill();
  }
  if (monitor_) {
    monitor_->close();
  }
  if (trainer_) {
    trainer_->close();
  }
}

tl::expected<void, MatchError> MatchRunner::start() {
  std::lock_guard lock(mutex_);
  if (config_.kind == ServerKind::External) {
    host_ = config_.host;
    info_.player_port = config_.port;
    info_.trainer_port = static_cast<std::uint16_t>(config_.port + 1);
    info_.coach_port = static_cast<std::uint16_t>(config_.port + 2);
  } else {
    host_ = "127.0.0.1";
    if (ports_ == nullptr) {
      info_.error = "no port pool";
      set_status(MatchStatus::Failed);
      return tl::unexpected(MatchError{MatchError::Code::Internal, *info_.error});
    }
    auto lease = ports_->lease();
    if (!lease) {
      info_.error = lease.error().message;
      set_status(MatchStatus::Failed);
      return tl::unexpected(MatchError{MatchError::Code::Busy, lease.error().message});
    }
    info_.player_port = lease->player();
    info_.trainer_port = lease->trainer();
    info_.coach_port = lease->coach();
    lease_ = std::move(*lease);
  }
  std::error_code error;
  std::filesystem::create_directories(options_.match_dir, error);
  if (error) {
    info_.error = "cannot create " + options_.match_dir.string() + ": " + error.message();
    lease_.reset();
    set_status(MatchStatus::Failed);
    return tl::unexpected(MatchError{MatchError::Code::Internal, *info_.error});
  }
  asio::post(strand_, [self = shared_from_this()] {
    std::lock_guard inner(self->mutex_);
    self->begin();
  });
  return {};
}

void MatchRunner::arm_ready_timer() {
  ready_timer_.expires_after(options_.ready_timeout);
  ready_timer_.async_wait([weak = weak_from_this()](const boost::system::error_code& error) {
    if (auto self = weak.lock()) {
      std::lock_guard lock(self->mutex_);
      self->on_ready_timeout(error);
    }
  });
}

void MatchRunner::begin() {
  if (over()) {
    check_done();
    return;
  }
  arm_ready_timer();
  if (config_.kind == ServerKind::External) {
    server_ready();
    return;
  }
  if (auto spawned = spawn_server(); !spawned) {
    fail(spawned.error());
    return;
  }
  log("server_started", "pid " + std::to_string(server_->pid()));
  // hamr-sim announces its ports once its sockets are bound; rcssserver
  // prints nothing reliable, so the monitor's dispinit retries find out.
  if (config_.kind == ServerKind::Rcssserver) {
    server_ready();
  }
}

std::vector<std::string> MatchRunner::server_argv() const {
  std::vector<std::string> argv;
  const bool embedded = config_.kind == ServerKind::Embedded;
  argv.push_back(embedded ? options_.sim_path.string() : config_.binary);
  std::map<std::string, std::string> options = {
      {"server::port", std::to_string(info_.player_port)},
      {"server::coach_port", std::to_string(info_.trainer_port)},
      {"server::olcoach_port", std::to_string(info_.coach_port)},
      {"server::synch_mode", config_.synch_mode ? "true" : "false"},
      {"server::half_time", std::to_string(config_.half_time)},
      {"server::nr_extra_halfs", "0"},
      {"server::penalty_shoot_outs", "false"},
      // The match ends by itself at time_over. The kick-off comes once
      // every player is in: kick_off_wait stopped cycles later, from
      // hamr-sim itself with the kick-off hold, else by the trainer's
      // `(start)` (connect_wait is only the fallback, far beyond any
      // start-up).
      {"server::auto_mode", "true"},
      {"server::connect_wait", "30000"},
      {"server::game_over_wait", "1"},
      // A trainer port that answers (for kill's disconnect_player and the
      // kick-off) while the referee still rules as in a normal match.
      {"server::coach_w_referee", "true"},
      {"server::game_log_dir", options_.match_dir.string()},
      {"server::text_log_dir", options_.match_dir.string()},
      {"server::game_log_dated", "false"},
      {"server::text_log_dated", "false"},
  };
  if (server_takes_seed(config_.kind)) {
    options["hamr::seed"] = std::to_string(config_.seed);
  }
  if (embedded) {
    options["hamr::result_file"] = (options_.match_dir / "result.json").string();
    // Our robots' datagrams skip the IP stack (a third of a synchronous
    // game's CPU was the kernel's loopback UDP path); others still use UDP.
    options["hamr::local_sockets"] = "true";
  }
  if (kick_off_hold()) {
    // Each robot joins before the same step whatever its start-up takes
    // (docs/bundles.md, Determinism), and the kick-off follows the last.
    options["hamr::expected_players"] =
        std::to_string(config_.left.players + config_.right.players);
    options["server::kick_off_wait"] = std::to_string(kKickOffWait);
    // A hold lasts as long as its actions take (a team's coach, a database
    // write, a kill), which under load can be far more than hamr-sim's
    // 200 ms default.
    options["server::synch_timeout_ms"] = "10000";
  }
  for (const auto& [name, value] : config_.options) {
    options[name] = value;
  }
  for (const auto& [name, value] : options) {
    argv.push_back(name + "=" + value);
  }
  return argv;
}

bool MatchRunner::local_transport() const { return config_.kind == ServerKind::Embedded; }

tl::expected<void, std::string> MatchRunner::spawn_server() {
  ProcessSpec spec;
  spec.argv = server_argv();
  spec.cwd = options_.match_dir;
  spec.stderr_log = options_.match_dir / "server.log";
  // rcssserver reports on stdout (hamr-sim its banner and result): the log
  // keeps both streams.
  spec.copy_stdout_to_log = true;
  if (config_.kind == ServerKind::Rcssserver) {
    // docs/rcssserver.md: its configuration folder in the match folder (not
    // ~/.rcssserver), its sockets on loopback, and its stderr read for the
    // missed-cycle reports.
    std::error_code missing;
    if (options_.loopback_bind.empty() ||
        !std::filesystem::is_regular_file(options_.loopback_bind, missing)) {
      return tl::unexpected("cannot keep rcssserver on loopback: the preload library " +
                            options_.loopback_bind.string() + " is not there");
    }
    const char* inherited = std::getenv("LD_PRELOAD");
    spec.env = rcssserver::environment(
        options_.match_dir, options_.loopback_bind,
        inherited != nullptr ? std::optional<std::string_view>(inherited) : std::nullopt);
    spec.stderr_to_stdout = true;
  }
  auto weak = weak_from_this();
  auto process = Process::spawn(
      strand_, std::move(spec),
      [weak](std::string_view line) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_server_line(line);
        }
      },
      [weak](const ExitStatus& status) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_server_exit(status);
        }
      });
  if (!process) {
    return tl::unexpected("cannot start the server: " + process.error().message);
  }
  server_ = *process;
  return {};
}

void MatchRunner::on_server_line(std::string_view line) {
  if (config_.kind == ServerKind::Rcssserver) {
    on_rcssserver_line(line);
    return;
  }
  if (config_.kind == ServerKind::Embedded && !monitor_ &&
      line.find("players on port ") != std::string_view::npos) {
    server_ready();
    return;
  }
  if (line.starts_with("{")) {
    const auto result = nlohmann::json::parse(line, nullptr, false);
    if (result.is_object() && result.contains("left") && result.contains("right")) {
      result_seen_ = true;
      info_.left_score = result["left"].value("score", info_.left_score);
      info_.right_score = result["right"].value("score", info_.right_score);
      const int cycles = result.value("cycles", 0);
      // The monitor may not have delivered the last frames: the server's
      // own count is the match's last cycle.
      info_.cycle = std::max(info_.cycle, cycles);
      if (cycles >= 2 * config_.half_time * 10) {
        time_over_seen_ = true;
      }
    }
  }
}

void MatchRunner::server_ready() {
  if (over()) {
    return;
  }
  auto weak = weak_from_this();
  const int attempts = static_cast<int>(
      std::max<long>(1, options_.ready_timeout.count() / kClientRetry.count()));
  monitor_ = MonitorClient::create(
      strand_,
      MonitorClient::Options{host_, info_.player_port, kClientRetry, attempts, local_transport()},
      [weak](const Frame& frame) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_frame(frame);
        }
      },
      [weak](const std::string& error) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_monitor_connect(error);
        }
      });
  monitor_->start();
  trainer_ = TrainerClient::create(
      strand_,
      TrainerClient::Options{host_, info_.trainer_port, kClientRetry, attempts, local_transport()},
      [weak](const std::string& reply) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_trainer_reply(reply);
        }
      },
      [weak](const std::string& error) {
        if (auto self = weak.lock()) {
          std::lock_guard lock(self->mutex_);
          self->on_trainer_connect(error);
        }
      });
  trainer_->start();
  if (kick_off_hold()) {
    trainer_->send("(eye on)");
    trainer_eye_ = true;
  }
}

bool MatchRunner::kick_off_hold() const {
  // External teams too: HELIOS base's coach picks its player types in the
  // stopped cycles before the kick-off (docs/opponents.md).
  return config_.kind == ServerKind::Embedded && config_.synch_mode;
}

bool MatchRunner::holding_for_sides() const {
  return kick_off_hold() && !all_in_ &&
         trainer_thinks_ >= config_.left.players + config_.right.players;
}

void MatchRunner::hold_at(std::vector<int> cycles) {
  std::lock_guard lock(mutex_);
  hold_cycles_ = std::move(cycles);
}

void MatchRunner::release_hold(int cycle) {
  std::lock_guard lock(mutex_);
  released_through_ = std::max(released_through_, cycle);
  // What the hold was for (a task's control lines) reaches every robot
  // before the next cycle: the (done) waits for it (controls_delivered) —
  // also when the release comes before the held cycle's (think) did (the
  // fault follows the cycle's frame, which the server sends first).
  deliver_before_done_ = true;
  if (awaiting_release_) {
    awaiting_release_ = false;
    answer_think();
  }
}

void MatchRunner::controls_delivered() {
  if (awaiting_release_ && deliver_before_done_) {
    awaiting_release_ = false;
    answer_think();
  }
}

void MatchRunner::on_trainer_reply(const std::string& reply) {
  if (reply.starts_with("(see_global ")) {
    const char* first = reply.data() + std::string_view("(see_global ").size();
    int time = 0;
    if (std::from_chars(first, reply.data() + reply.size(), time).ec == std::errc{}) {
      trainer_cycle_ = time;
    }
    return;
  }
  if (reply.starts_with("(think)")) {
    ++trainer_thinks_;
    answer_think();
    return;
  }
  log("trainer_reply", reply);
}

void MatchRunner::answer_think() {
  if (!trainer_ || awaiting_release_) {
    return;
  }
  if (holding_for_sides()) {
    awaiting_release_ = true;
    return;
  }
  const auto pending = std::find_if(hold_cycles_.begin(), hold_cycles_.end(),
                                    [this](int cycle) { return cycle > released_through_; });
  if (pending != hold_cycles_.end() && trainer_cycle_ >= *pending) {
    awaiting_release_ = true;
    return;
  }
  if (deliver_before_done_) {
    if (left_->controls_pending() || right_->controls_pending()) {
      awaiting_release_ = true;
      return;
    }
    deliver_before_done_ = false;
  }
  if (pending == hold_cycles_.end() && trainer_eye_ && all_in_) {
    // Executed on arrival, before the (done): the next cycles wait for the
    // players only.
    trainer_->send("(eye off)");
    trainer_eye_ = false;
  }
  trainer_->send("(done)");
}

void MatchRunner::on_monitor_connect(const std::string& error) {
  if (over()) {
    return;
  }
  if (!error.empty()) {
    fail(error);
    return;
  }
  monitor_connected_ = true;
  start_left_when_clients_in();
}

void MatchRunner::on_trainer_connect(const std::string& error) {
  if (over()) {
    return;
  }
  if (error.empty()) {
    trainer_connected_ = true;
    start_left_when_clients_in();
    return;
  }
  // Without a trainer there is no kick-off: the match would stay at cycle 0.
  fail("the trainer could not connect to port " + std::to_string(info_.trainer_port) + ": " +
       error + " (the server must run with server::coach_w_referee=true)");
}

void MatchRunner::start_left_when_clients_in() {
  if (!monitor_connected_ || !trainer_connected_ || starting_side_) {
    return;
  }
  starting_side_ = rcss::Side::Left;
  left_->start();
}

void MatchRunner::on_ready_timeout(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted || info_.status != MatchStatus::Starting) {
    return;
  }
  if (!monitor_) {
    fail("the server did not become ready");
  } else if (starting_side_) {
    fail(launcher(*starting_side_).waiting_for());
  }
}

void MatchRunner::team_ready(rcss::Side side) {
  if (over() || starting_side_ != side) {
    return;
  }
  if (side == rcss::Side::Left) {
    starting_side_ = rcss::Side::Right;
    right_->start();
    return;
  }
  starting_side_.reset();
  all_robots_in();
}

TeamLauncher& MatchRunner::launcher(rcss::Side side) const {
  return side == rcss::Side::Left ? *left_ : *right_;
}

TeamHost::Locked MatchRunner::locked() {
  return [weak = weak_from_this()](const std::function<void()>& job) {
    if (auto self = weak.lock()) {
      std::lock_guard lock(self->mutex_);
      job();
    }
  };
}

void MatchRunner::processes_changed() {
  if (config_.kind == ServerKind::External && !over() && !any_team_alive() &&
      info_.status == MatchStatus::Running) {
    if (time_over_seen_) {
      finish(MatchStatus::Finished);
    } else {
      fail("every robot left before time_over");
    }
  }
  check_done();
}

bool MatchRunner::any_team_alive() const { return left_->alive() || right_->alive(); }

void MatchRunner::all_robots_in() {
  ready_timer_.cancel();
  all_in_ = true;
  if (awaiting_release_) {
    // The step after the last player's join waited for the sides to be
    // ready (a coach's player types): it may come now.
    awaiting_release_ = false;
    answer_think();
  }
  // With the kick-off hold hamr-sim kicks off by itself kick_off_wait
  // steps after the players it expects are in. Any other server (rcssserver,
  // an external one, hamr-sim in real time) gets the trainer's `(start)` as
  // many of its frames later: a side that joined last moves its players to
  // their places and its coach picks their types in those stopped cycles
  // (at an immediate kick-off HELIOS base's players stood off the pitch on
  // rcssserver, and the last two of our robots to join on hamr-sim in real
  // time).
  if (!kick_off_hold()) {
    if (const int wait = kick_off_wait(); wait > 0) {
      start_after_frames_ = wait;
    } else {
      send_start();
    }
  }
  info_.started_at = std::chrono::system_clock::now();
  set_status(MatchStatus::Running);
}

void MatchRunner::send_start() {
  if (trainer_) {
    trainer_->send("(start)");
  }
}

int MatchRunner::kick_off_wait() const {
  int cycles = kKickOffWait;
  if (const auto set = config_.options.find("server::kick_off_wait");
      set != config_.options.end()) {
    // Read as hamr-sim reads its options (it refuses a bad one before the
    // match, Manager::start_match); another server's value this cannot
    // read leaves kKickOffWait.
    static_cast<void>(rcss::params::assign_value(cycles, set->first, set->second));
  }
  return std::max(0, cycles);
}

void MatchRunner::on_frame(const Frame& frame) {
  if (start_after_frames_ > 0) {
    if (frame.play_mode != rcss::PlayMode::BeforeKickOff) {
      start_after_frames_ = 0;  // the server kicked off by itself
    } else if (--start_after_frames_ == 0) {
      send_start();
    }
  }
  const bool score_changed =
      frame.left_score != info_.left_score || frame.right_score != info_.right_score;
  // Frames trail the server under load: one that arrives after the result
  // line must not take the cycle back.
  info_.cycle = std::max(info_.cycle, frame.cycle);
  info_.play_mode = std::string(rcss::to_string(frame.play_mode));
  if (!result_seen_) {
    info_.left_score = frame.left_score;
    info_.right_score = frame.right_score;
  }
  if (frame.play_mode == rcss::PlayMode::TimeOver) {
    time_over_seen_ = true;
  }
  const bool play_on = frame.play_mode == rcss::PlayMode::PlayOn;
  if (play_on_ && !play_on) {
    ++stoppages_;
  }
  play_on_ = play_on;
  if (observer_) {
    close_telemetry_batch();
    asio::post(strand_, [observer = observer_, match = id_, frame] {
      observer->on_frame(match, frame);
    });
  }
  if (score_changed && !result_seen_) {
    notify_status();
  }
  left_->on_frame(frame);
  right_->on_frame(frame);
}

void MatchRunner::on_server_exit(const ExitStatus& status) {
  server_exited_ = true;
  log("server_exited", describe_exit(status.code, status.signal));
  if (monitor_) {
    monitor_->close();
  }
  if (trainer_) {
    trainer_->close();
  }
  if (stop_requested_) {
    terminate_robots();
  } else if (!over()) {
    if (time_over_seen_ && status.code == 0) {
      end_after_time_over();
    } else if (rcssserver_option_error_) {
      fail("rcssserver refused its command line: " + *rcssserver_option_error_ + " (" +
           describe_exit(status.code, status.signal) + "; server.log has the rest)");
    } else if (rcssserver_gave_up_) {
      fail("rcssserver quit before time_over: it waited 1.25 s in each of 20 cycles in a row "
           "for a silent client (" + describe_exit(status.code, status.signal) + ")");
    } else {
      fail("the server ended before time_over (" + describe_exit(status.code, status.signal) +
           ")");
    }
  }
  check_done();
}

void MatchRunner::on_rcssserver_line(std::string_view line) {
  const rcssserver::ReportLine report = rcssserver::read_report_line(line);
  switch (report.kind) {
    case rcssserver::ReportLine::Kind::MissedCycle:
      if (missed_cycles_.missed(report.cycle)) {
        // A robot of ours that stopped answering is ended (as a dead one
        // costs rcssserver nothing: its closed socket disables the player),
        // so the match goes on at full speed instead of rcssserver quitting.
        std::string ended;
        for (TeamLauncher* team : {left_.get(), right_.get()}) {
          for (const std::string& id : team->end_silent_robots(missed_cycles_.first())) {
            ended += (ended.empty() ? "" : ", ") + id;
          }
        }
        log("clients_silent",
            "rcssserver waited 1.25 s for a (done) in cycles " +
                std::to_string(missed_cycles_.first()) + " to " +
                std::to_string(missed_cycles_.last()) + " (synch mode): " +
                (ended.empty() ? "no robot of ours is silent; rcssserver quits after 20 such "
                                 "cycles in a row"
                               : "killed the silent " + ended));
      }
      break;
    case rcssserver::ReportLine::Kind::GaveUpWaiting:
      rcssserver_gave_up_ = true;
      break;
    case rcssserver::ReportLine::Kind::RandomSeed:
      // It takes no seed (the match has none): the one it chose is kept in
      // the event log, for whoever compares runs.
      log("server_seed", "rcssserver chose its own random seed " + std::to_string(report.seed));
      break;
    case rcssserver::ReportLine::Kind::OptionError:
      rcssserver_option_error_ = report.text;
      break;
    case rcssserver::ReportLine::Kind::GameOver:
      // Its time is over, whether or not the monitor delivered the
      // time_over frame before the server exits (under load it trails).
      time_over_seen_ = true;
      break;
    case rcssserver::ReportLine::Kind::FinalScore:
      // The server's own count, as hamr-sim's result line: the monitor may
      // have missed the last goal's frames.
      result_seen_ = true;
      info_.left_score = report.left;
      info_.right_score = report.right;
      break;
    case rcssserver::ReportLine::Kind::Other:
      break;
  }
}

void MatchRunner::end_after_time_over() {
  // The match is finished once its robots are gone, so that every line of
  // their telemetry (their last cycles' says and heards, each telemetry_end)
  // is recorded before the status, the summary and an experiment's outcome
  // are: finishing at the server's exit counted what the pipes happened to
  // have delivered by then (docs/bundles.md, Determinism).
  ending_ = true;
  for (TeamLauncher* team : {left_.get(), right_.get()}) {
    team->cancel_restarts();
  }
  if (config_.left.command || config_.right.command) {
    // An external team may not notice the end: SIGTERM (SIGKILL after the
    // grace) at once, as ever.
    terminate_robots();
    return;
  }
  // hamr-agent robots leave by themselves when they read time_over, which
  // the server sent before it exited; a SIGTERM now would stop each at
  // whatever message it had read. Whoever is still there after
  // kLeaveAfterTimeOver gets it.
  end_timer_.expires_after(kLeaveAfterTimeOver);
  end_timer_.async_wait([weak = weak_from_this()](const boost::system::error_code& error) {
    if (auto self = weak.lock(); self && !error) {
      std::lock_guard lock(self->mutex_);
      self->terminate_robots();
    }
  });
}

void MatchRunner::terminate_robots() {
  for (TeamLauncher* team : {left_.get(), right_.get()}) {
    team->cancel_restarts();
    team->terminate();
  }
}

void MatchRunner::fail(const std::string& why) {
  if (over()) {
    return;
  }
  info_.error = why;
  ready_timer_.cancel();
  for (TeamLauncher* team : {left_.get(), right_.get()}) {
    team->cancel_restarts();
    team->kill_all();
  }
  if (server_ && !server_exited_) {
    server_->kill();
  }
  if (monitor_) {
    monitor_->close();
  }
  if (trainer_) {
    trainer_->close();
  }
  finish(MatchStatus::Failed);
  check_done();
}

void MatchRunner::finish(MatchStatus status) {
  ready_timer_.cancel();
  info_.ended_at = std::chrono::system_clock::now();
  set_status(status);
}

void MatchRunner::set_status(MatchStatus status) {
  info_.status = status;
  notify_status();
}

bool MatchRunner::final_status() const {
  return info_.status != MatchStatus::Starting && info_.status != MatchStatus::Running;
}

bool MatchRunner::over() const { return stop_requested_ || ending_ || final_status(); }

MatchError MatchRunner::not_running() const {
  const std::string state = final_status() ? to_string(info_.status)
                            : ending_       ? "over (its robots are leaving)"
                                            : "stopping";
  return MatchError{MatchError::Code::NotRunning,
                    "match " + std::to_string(id_) + " is " + state};
}

bool MatchRunner::server_alive() const { return server_ && !server_exited_; }

void MatchRunner::check_done() {
  if (!over() || server_alive() || any_team_alive()) {
    return;
  }
  if (!final_status()) {
    // A match past time_over is finished, a stop complete, once its
    // processes are gone.
    end_timer_.cancel();
    finish(ending_ ? MatchStatus::Finished : MatchStatus::Stopped);
  }
  lease_.reset();
  for (auto& handler : std::exchange(done_handlers_, {})) {
    asio::post(strand_, std::move(handler));
  }
}

bool MatchRunner::done() const {
  std::lock_guard lock(mutex_);
  return final_status() && !server_alive() && !any_team_alive();
}

void MatchRunner::when_done(std::function<void()> handler) {
  {
    std::lock_guard lock(mutex_);
    done_handlers_.push_back(std::move(handler));
  }
  asio::post(strand_, [self = shared_from_this()] {
    std::lock_guard lock(self->mutex_);
    self->check_done();
  });
}

MatchInfo MatchRunner::info() const {
  std::lock_guard lock(mutex_);
  return info_;
}

std::vector<RobotInfo> MatchRunner::robots() const {
  std::lock_guard lock(mutex_);
  auto result = left_->robots();
  auto right = right_->robots();
  result.insert(result.end(), right.begin(), right.end());
  return result;
}

tl::expected<TeamLauncher*, MatchError> MatchRunner::commandable(const std::string& robot_id) {
  TeamLauncher* team = nullptr;
  for (TeamLauncher* side : {left_.get(), right_.get()}) {
    if (side->robot(robot_id)) {
      team = side;
    }
  }
  if (team == nullptr) {
    return tl::unexpected(robot_not_found(robot_id));
  }
  if (over()) {
    return tl::unexpected(not_running());
  }
  return team;
}

tl::expected<RobotInfo, MatchError> MatchRunner::robot(const std::string& robot_id) const {
  std::lock_guard lock(mutex_);
  for (const TeamLauncher* side : {left_.get(), right_.get()}) {
    if (auto found = side->robot(robot_id)) {
      return *found;
    }
  }
  return tl::unexpected(robot_not_found(robot_id));
}

tl::expected<void, MatchError> MatchRunner::takes_control(rcss::Side side) const {
  std::lock_guard lock(mutex_);
  return launcher(side).takes_control();
}

tl::expected<void, MatchError> MatchRunner::send_control(const std::string& robot_id,
                                                         const std::string& line) {
  std::lock_guard lock(mutex_);
  auto team = commandable(robot_id);
  if (!team) {
    return tl::unexpected(team.error());
  }
  return (*team)->send_control(robot_id, line);
}

tl::expected<int, MatchError> MatchRunner::send_control_side(rcss::Side side,
                                                             const std::string& line) {
  std::lock_guard lock(mutex_);
  if (over()) {
    return tl::unexpected(not_running());
  }
  return launcher(side).send_control_side(line);
}

tl::expected<RobotInfo, MatchError> MatchRunner::kill_robot(const std::string& robot_id) {
  std::lock_guard lock(mutex_);
  auto team = commandable(robot_id);
  if (!team) {
    return tl::unexpected(team.error());
  }
  return (*team)->kill_robot(robot_id);
}

tl::expected<RobotInfo, MatchError> MatchRunner::restart_robot(const std::string& robot_id) {
  std::lock_guard lock(mutex_);
  auto team = commandable(robot_id);
  if (!team) {
    return tl::unexpected(team.error());
  }
  if (info_.status != MatchStatus::Running) {
    return tl::unexpected(MatchError{
        MatchError::Code::RobotNotRunning,
        "match " + std::to_string(id_) + " is still starting its robots; restart " + robot_id +
            " once it runs"});
  }
  return (*team)->restart_robot(robot_id);
}

void MatchRunner::stop() {
  std::lock_guard lock(mutex_);
  if (ending_ && !final_status()) {
    // Played to its end: it stays finished, its robots go now.
    terminate_robots();
    return;
  }
  if (over()) {
    return;
  }
  stop_requested_ = true;
  ready_timer_.cancel();
  for (TeamLauncher* team : {left_.get(), right_.get()}) {
    team->cancel_restarts();
    team->ask_to_leave();
  }
  if (server_alive()) {
    // The robots follow when the server is gone (on_server_exit).
    server_->terminate(options_.grace);
  } else {
    terminate_robots();
    if (monitor_) {
      monitor_->close();
    }
    if (trainer_) {
      trainer_->close();
    }
  }
  asio::post(strand_, [self = shared_from_this()] {
    std::lock_guard inner(self->mutex_);
    self->check_done();
  });
}

void MatchRunner::notify_status() {
  if (observer_) {
    close_telemetry_batch();
    asio::post(strand_, [observer = observer_, info = info_] { observer->on_status(info); });
  }
}

void MatchRunner::robot_changed(const RobotInfo& robot) {
  if (observer_) {
    close_telemetry_batch();
    asio::post(strand_, [observer = observer_, match = id_, info = robot] {
      observer->on_process(match, info);
    });
  }
}

void MatchRunner::restart_pending_changed(const RobotInfo& robot) {
  if (observer_) {
    close_telemetry_batch();
    asio::post(strand_, [observer = observer_, match = id_, info = robot] {
      observer->on_restart_pending(match, info);
    });
  }
}

void MatchRunner::telemetry(const std::string& robot_id, std::string_view line) {
  if (!observer_) {
    return;
  }
  if (!telemetry_batch_) {
    telemetry_batch_ = std::make_shared<std::vector<TelemetryLine>>();
    asio::post(strand_, [weak = weak_from_this(), observer = observer_, match = id_,
                         batch = telemetry_batch_] {
      if (auto self = weak.lock()) {
        // Closed: lines from now on go into a batch posted after this one.
        std::lock_guard lock(self->mutex_);
        if (self->telemetry_batch_ == batch) {
          self->telemetry_batch_.reset();
        }
      }
      for (auto& [robot, text] : *batch) {
        observer->on_telemetry(match, robot, std::move(text));
      }
    });
  }
  telemetry_batch_->emplace_back(robot_id, std::string(line));
}

void MatchRunner::close_telemetry_batch() { telemetry_batch_.reset(); }

void MatchRunner::log(std::string kind, std::string text) {
  if (observer_) {
    close_telemetry_batch();
    asio::post(strand_, [observer = observer_, match = id_, kind = std::move(kind),
                         text = std::move(text)] { observer->on_log(match, kind, text); });
  }
}

bool MatchRunner::server_disconnects_players() const {
  // An external server may be either; the command is tried.
  return config_.kind != ServerKind::Rcssserver;
}

void MatchRunner::disconnect_player(const std::string& team, int unum) {
  // rcssserver would answer (error unknown_command): a killed hamr-agent
  // leaves through its closed socket instead.
  if (trainer_ && server_disconnects_players()) {
    trainer_->disconnect_player(team, unum);
  }
}

}  // namespace hamr::server::match
