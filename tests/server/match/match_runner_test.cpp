#include "server/match/match_runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "agent/coach/type_assignment.hpp"
#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/sexpr/reader.hpp"
#include "tests/support/free_ports.hpp"
#include "tests/support/wait.hpp"

namespace hamr::server::match {
namespace {

namespace fs = std::filesystem;
using test_support::gone_within;
using test_support::run_until;
using namespace std::chrono_literals;

// Records everything a runner reports. Used from the io thread only.
class Recorder : public MatchObserver {
 public:
  void on_status(const MatchInfo& match) override {
    statuses.push_back(match);
    if (match.status != MatchStatus::Starting && match.status != MatchStatus::Running &&
        lines_at_end.empty()) {
      for (const auto& [robot, lines] : telemetry) {
        lines_at_end[robot] = lines.size();
      }
    }
  }
  void on_frame(long long, const Frame& frame) override {
    ++frames;
    if (last_frame.play_mode == rcss::PlayMode::PlayOn &&
        frame.play_mode != rcss::PlayMode::PlayOn) {
      ++stoppages;
    }
    last_frame = frame;
    max_players = std::max(max_players, frame.players.size());
  }
  void on_telemetry(long long, const std::string& robot_id, std::string line) override {
    telemetry[robot_id].push_back(std::move(line));
  }
  void on_process(long long, const RobotInfo& robot) override {
    processes.push_back(robot);
    if (robot.pid) {
      pids.insert(*robot.pid);
    }
  }
  void on_restart_pending(long long, const RobotInfo& robot) override {
    pending.push_back(robot);
  }
  void on_log(long long, const std::string& kind, const std::string& text) override {
    logs.emplace_back(kind, text);
    if (kind == "server_started") {
      server_pid = std::stoi(text.substr(text.find(' ') + 1));
    }
  }

  MatchStatus last_status() const {
    return statuses.empty() ? MatchStatus::Starting : statuses.back().status;
  }
  bool saw_status(MatchStatus status) const {
    return std::any_of(statuses.begin(), statuses.end(),
                       [status](const MatchInfo& m) { return m.status == status; });
  }

  std::vector<MatchInfo> statuses;
  int frames = 0;
  Frame last_frame;
  std::size_t max_players = 0;
  std::map<std::string, std::vector<std::string>> telemetry;
  // How many telemetry lines each robot had given when the match's final
  // status came.
  std::map<std::string, std::size_t> lines_at_end;
  std::vector<RobotInfo> processes;
  std::set<int> pids;
  int server_pid = 0;
  std::vector<std::pair<std::string, std::string>> logs;
  std::vector<RobotInfo> pending;
  // Frames that left play_on for another play mode.
  int stoppages = 0;
};

// One runner on its own io_context, ports and directory.
class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto base = test_support::free_udp_base(3 * 4);
    ASSERT_NE(base, 0);
    pool_ = std::make_unique<supervisor::PortPool>(base, 4);
    dir_ = fs::temp_directory_path() /
           ("hamr-runner-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    runner_.reset();
    fs::remove_all(dir_);
  }

  // A 2-a-side synchronous match of `half_time` seconds per half; `options`
  // are added to the server's; `kind` rcssserver runs hamr-sim as the
  // user's binary.
  void start(int half_time, int players = 2,
             const std::map<std::string, std::string>& options = {},
             ServerKind kind = ServerKind::Embedded,
             std::optional<TeamConfig> left = std::nullopt,
             std::optional<TeamConfig> right = std::nullopt) {
    MatchConfig config;
    config.kind = kind;
    config.binary = rcssserver_binary_;
    config.half_time = half_time;
    config.seed = 11;
    config.synch_mode = synch_mode_;
    config.left.players = players;
    config.right.players = players;
    if (left) {
      config.left = *left;
    }
    if (right) {
      config.right = *right;
    }
    config.options["server::synch_timeout_ms"] = "500";
    // The test's options win (insert() kept the 500 ms above, so a hold
    // gave way after half a second).
    for (const auto& [name, value] : options) {
      config.options[name] = value;
    }
    RunnerOptions runner_options{HAMR_SIM_PATH, agent_path_, dir_, 20s, 2s};
    runner_options.loopback_bind = HAMR_LOOPBACK_BIND_PATH;
    runner_ = MatchRunner::create(io_, 1, config, runner_options, pool_.get(), recorder_);
    if (!holds_.empty()) {
      runner_->hold_at(holds_);
    }
    auto started = runner_->start();
    ASSERT_TRUE(started) << started.error().message;
  }

  // What a robot wrote to stderr and where the match stands: the failure
  // message of a wait that timed out.
  std::string describe(const std::string& robot_id) {
    std::ifstream in(dir_ / (robot_id + ".log"));
    const MatchInfo info = runner_->info();
    return "cycle " + std::to_string(info.cycle) + ", " + info.play_mode + ", status " +
           to_string(info.status) + " (" + info.error.value_or("") + "), " + robot_id + " " +
           to_string(runner_->robot(robot_id)->state) + ", log:\n" +
           std::string(std::istreambuf_iterator<char>(in), {});
  }

  bool run_until_status(MatchStatus status, std::chrono::milliseconds timeout = 60s) {
    return run_until(io_, [&] { return recorder_->saw_status(status); }, timeout);
  }
  bool run_until_done(std::chrono::milliseconds timeout = 60s) {
    bool done = false;
    runner_->when_done([&] { done = true; });
    return run_until(io_, [&] { return done; }, timeout);
  }
  void expect_no_process_left() {
    EXPECT_EQ(pool_->leased(), 0);
    for (const int pid : recorder_->pids) {
      EXPECT_TRUE(gone_within(pid, 5s)) << "pid " << pid;
    }
    ASSERT_NE(recorder_->server_pid, 0);
    EXPECT_TRUE(gone_within(recorder_->server_pid, 5s));
  }

  boost::asio::io_context io_;
  std::unique_ptr<supervisor::PortPool> pool_;
  fs::path dir_;
  // The program a match of kind rcssserver runs (write_fake_rcssserver).
  std::string rcssserver_binary_ = HAMR_SIM_PATH;
  // The robots' program.
  fs::path agent_path_ = HAMR_AGENT_PATH;
  // The cycles the next start()'s runner holds at (MatchRunner::hold_at).
  std::vector<int> holds_;
  // Whether the next start()'s server runs synchronously.
  bool synch_mode_ = true;

  // Makes the rcssserver of the next start() a shell script in the match
  // folder that runs `body` (rcssserver's behaviour, scripted).
  void write_fake_rcssserver(const std::string& body) {
    fs::create_directories(dir_);
    const fs::path script = dir_ / "fake-rcssserver.sh";
    std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(script, fs::perms::owner_all);
    rcssserver_binary_ = script.string();
  }
  std::shared_ptr<Recorder> recorder_ = std::make_shared<Recorder>();
  std::shared_ptr<MatchRunner> runner_;
};

// An LMA team with every layer muted (issue 10's "comm off") talks, and so
// blocks, nothing from its very first cycle: the layers go on the command
// line.
TEST_F(RunnerTest, ASilentLmaTeamSaysAndBlocksNothingFromItsFirstCycle) {
  TeamConfig lma;
  lma.name = "LMA";
  lma.architecture = Architecture::Lma;
  lma.players = 2;
  lma.comm_layers = std::vector<std::string>{};
  start(3, 2, {}, ServerKind::Embedded, lma);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  for (const char* id : {"left-1", "left-2"}) {
    const auto& lines = recorder_->telemetry[id];
    ASSERT_FALSE(lines.empty()) << id;
    for (const auto& line : lines) {
      const auto event = nlohmann::json::parse(line);
      EXPECT_NE(event["event"], "say") << id << ": " << line;
      EXPECT_NE(event["event"], "blocked") << id << ": " << line;
    }
    const auto end = nlohmann::json::parse(lines.back());
    ASSERT_EQ(end["event"], "telemetry_end") << id;
    EXPECT_EQ(end["blocked"]["total"], 0) << id;
  }
  expect_no_process_left();
}

TEST_F(RunnerTest, PlaysAMatchToTheEnd) {
  start(3);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  const MatchInfo info = runner_->info();
  EXPECT_EQ(info.status, MatchStatus::Finished);
  EXPECT_FALSE(info.error);
  EXPECT_EQ(info.seed, 11U);
  EXPECT_TRUE(info.started_at && info.ended_at);
  EXPECT_TRUE(recorder_->saw_status(MatchStatus::Running));
  // UDP: under load some frames may be lost, so only what must hold.
  EXPECT_GT(recorder_->frames, 0);
  EXPECT_EQ(recorder_->max_players, 4U);
  // The score is hamr-sim's result.
  std::ifstream in(dir_ / "result.json");
  const auto result = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_EQ(info.left_score, result["left"]["score"].get<int>());
  EXPECT_EQ(info.right_score, result["right"]["score"].get<int>());
  // The match's last cycle is the server's count, even when the monitor's
  // last frames were lost.
  EXPECT_EQ(info.cycle, result["cycles"].get<int>());
  EXPECT_EQ(recorder_->statuses.back().cycle, info.cycle);
  EXPECT_EQ(result["left"]["name"], "HAMR");
  EXPECT_EQ(result["right"]["name"], "Reactive");
  const auto robots = runner_->robots();
  ASSERT_EQ(robots.size(), 4U);
  for (const RobotInfo& robot : robots) {
    EXPECT_EQ(robot.state, RobotState::Exited) << robot.id;
    ASSERT_TRUE(robot.exit) << robot.id;
    EXPECT_EQ(robot.exit->code, 0) << robot.id;
    EXPECT_FALSE(robot.killed_by_request);
    EXPECT_TRUE(fs::exists(robot.log)) << robot.id;
    const auto& lines = recorder_->telemetry[robot.id];
    ASSERT_FALSE(lines.empty()) << robot.id;
    const auto last = nlohmann::json::parse(lines.back());
    EXPECT_EQ(last["event"], "telemetry_end") << robot.id;
    EXPECT_EQ(last["robot"], robot.unum) << robot.id;
    EXPECT_EQ(last["sent"].get<std::size_t>(), lines.size() - 1) << robot.id;
  }
  EXPECT_EQ(robots[0].id, "left-1");
  EXPECT_TRUE(robots[0].goalie);
  EXPECT_EQ(robots[3].id, "right-2");
  expect_no_process_left();
  // server.log holds what the server wrote to stdout too (rcssserver's
  // whole report goes there): the banner and the score line.
  std::ifstream log(dir_ / "server.log");
  const std::string server_log(std::istreambuf_iterator<char>(log), {});
  EXPECT_NE(server_log.find("hamr-sim: players on port "), std::string::npos) << server_log;
  EXPECT_NE(server_log.find("Score: "), std::string::npos) << server_log;
}

// What a match played from a seed leaves that another play of it must
// repeat: every command the server took, in its cycle and order (the text
// log), the game log's play modes, scores and every cycle's positions (its
// header, which names ports and folders, left out), and the result.
struct Replayable {
  std::vector<std::string> text_log;
  std::vector<std::string> game_log;
  nlohmann::json result;
};

std::vector<std::string> lines_of(const fs::path& file, bool game_log_body) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (game_log_body && (line.starts_with("ULG") || line.starts_with("(server_param") ||
                          line.starts_with("(player_param") ||
                          line.starts_with("(player_type"))) {
      continue;
    }
    lines.push_back(line);
  }
  return lines;
}

// The text log in `dir` has the referee's first kick-off at least 50
// stopped cycles after the last player's (init).
void expect_kick_off_fifty_stopped_cycles_after_the_last_join(const fs::path& dir) {
  std::vector<std::string> text_log;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".rcl") {
      text_log = lines_of(entry.path(), false);
    }
  }
  int last_join = -1;
  std::optional<int> kick_off;
  for (const std::string& line : text_log) {
    if (!line.starts_with("0,")) {
      continue;
    }
    const int stopped = std::stoi(line.substr(2));
    if (line.find("(init ") != std::string::npos) {
      last_join = stopped;
    }
    if (!kick_off && line.find("(referee kick_off_") != std::string::npos) {
      kick_off = stopped;
    }
  }
  ASSERT_GE(last_join, 0);
  ASSERT_TRUE(kick_off);
  EXPECT_GE(*kick_off - last_join, 50) << "joined at 0," << last_join << ", kick-off at 0,"
                                       << *kick_off;
}

Replayable read_replayable(const fs::path& dir) {
  Replayable played;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".rcl") {
      played.text_log = lines_of(entry.path(), false);
    } else if (entry.path().extension() == ".rcg") {
      played.game_log = lines_of(entry.path(), true);
    }
  }
  std::ifstream in(dir / "result.json");
  played.result = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  played.result.erase("game_log");
  played.result.erase("text_log");
  return played;
}

// "" when the two are equal, else the first line where they differ.
std::string first_difference(const std::vector<std::string>& a,
                             const std::vector<std::string>& b) {
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string left = i < a.size() ? a[i] : "(end)";
    const std::string right = i < b.size() ? b[i] : "(end)";
    if (left != right) {
      return "line " + std::to_string(i + 1) + ": " + left.substr(0, 200) + " | " +
             right.substr(0, 200);
    }
  }
  return "";
}

TEST_F(RunnerTest, TheSameSeedPlaysTheSameMatchHoweverSlowlyItsRobotsStart) {
  // Issue 14, determinism cause 2: each robot joined at whatever TIME-0
  // step its start-up took (hamr-sim stepped every 50 ms meanwhile) and the
  // kick-off came when the runner saw the last one in, so a loaded machine
  // played another game from the same seed. Now hamr-sim holds each step
  // until the robot it waits for is in and kicks off kick_off_wait steps
  // after the last. The second play's robots take 0.3 s longer each to
  // start, as on a loaded machine. No missed (done) may decide either.
  const std::map<std::string, std::string> options = {{"server::synch_timeout_ms", "10000"}};
  start(3, 3, options);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  const Replayable first = read_replayable(dir_);
  const fs::path first_dir = dir_;
  runner_.reset();

  dir_ = first_dir.string() + "-again";
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  agent_path_ = dir_ / "slow-agent.sh";
  std::ofstream(agent_path_) << "#!/bin/sh\nsleep 0.3\nexec '" HAMR_AGENT_PATH "' \"$@\"\n";
  fs::permissions(agent_path_, fs::perms::owner_all);
  recorder_ = std::make_shared<Recorder>();
  start(3, 3, options);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  const Replayable second = read_replayable(dir_);
  fs::remove_all(first_dir);

  ASSERT_FALSE(first.text_log.empty());
  ASSERT_FALSE(first.game_log.empty());
  EXPECT_EQ(first.result, second.result);
  EXPECT_EQ(first_difference(first.text_log, second.text_log), "");
  EXPECT_EQ(first_difference(first.game_log, second.game_log), "");
  // The kick-off came after the runner's 50 stopped cycles, not before.
  const auto kick_off = std::find_if(first.text_log.begin(), first.text_log.end(),
                                     [](const std::string& line) {
                                       return line.ends_with("(referee kick_off_l)");
                                     });
  ASSERT_NE(kick_off, first.text_log.end());
  EXPECT_TRUE(kick_off->starts_with("0,")) << *kick_off;
  EXPECT_GE(std::stoi(kick_off->substr(2)), 50) << *kick_off;
  expect_no_process_left();
}

// A robot's telemetry without what wall time decides (cycle_stats'
// decision_us), one line a line.
std::vector<std::string> timeless(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const auto& line : lines) {
    auto event = nlohmann::json::parse(line);
    event.erase("decision_us");
    out.push_back(event.dump());
  }
  return out;
}

TEST_F(RunnerTest, ATaskAndAKillAtHeldCyclesGiveTheSameTelemetryHoweverTheRobotsAreTimed) {
  // Issue 14: the same seeded game with a task and a kill (as an
  // experiment's faults give them, at held cycles) must leave the same
  // record whatever the robots' timing. It did not: the match finished at
  // the server's exit with the robots' last lines still in their pipes
  // (message counts short by a few), a kill's SIGKILL took the lines its
  // robot had not written yet, a task took effect in the held cycle's
  // decision or the next one's as the line happened to come, and so did a
  // team's formation (a control line after the first telemetry line). The
  // second play's robots start 0.3 s later each and write their telemetry
  // every 30 ms instead of every cycle.
  const std::map<std::string, std::string> options = {{"server::synch_timeout_ms", "10000"}};
  constexpr int kTaskCycle = 20;
  constexpr int kKillCycle = 40;
  const std::string task =
      R"({"type":"inject_task","id":1,"kind":"goto","params":{"x":-10,"y":5},"priority":0,)"
      R"("deadline_cycles":0,"robots_needed":1})";
  TeamConfig hamr;
  hamr.name = "HAMR";
  hamr.players = 3;
  hamr.formation = "4-3-3";
  std::vector<std::map<std::string, std::vector<std::string>>> plays;
  std::vector<nlohmann::json> results;
  const fs::path first_dir = dir_;
  for (int play = 0; play < 2; ++play) {
    if (play == 1) {
      dir_ = first_dir.string() + "-again";
      fs::remove_all(dir_);
      fs::create_directories(dir_);
      agent_path_ = dir_ / "slow-agent.sh";
      std::ofstream(agent_path_) << "#!/bin/sh\nsleep 0.3\nexec '" HAMR_AGENT_PATH
                                    "' \"$@\" --telemetry-flush-ms 30\n";
      fs::permissions(agent_path_, fs::perms::owner_all);
      recorder_ = std::make_shared<Recorder>();
    }
    start(5, 3, options, ServerKind::Embedded, hamr);
    runner_->hold_at({kTaskCycle, kKillCycle});
    ASSERT_TRUE(run_until(io_, [&] { return runner_->info().cycle >= kTaskCycle; }, 60s))
        << describe("left-1");
    EXPECT_EQ(runner_->send_control_side(rcss::Side::Left, task).value_or(-1), 3);
    runner_->release_hold(kTaskCycle);
    ASSERT_TRUE(run_until(io_, [&] { return runner_->info().cycle >= kKillCycle; }, 60s))
        << describe("left-2");
    ASSERT_TRUE(runner_->kill_robot("left-2"));
    runner_->release_hold(kKillCycle);
    ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
    ASSERT_TRUE(run_until_done());
    const auto killed = runner_->robot("left-2");
    ASSERT_TRUE(killed && killed->exit);
    EXPECT_EQ(killed->exit->cycle, kKillCycle);
    for (const RobotInfo& robot : runner_->robots()) {
      const auto& lines = recorder_->telemetry[robot.id];
      ASSERT_FALSE(lines.empty()) << robot.id;
      // Every line was in when the match finished.
      EXPECT_EQ(recorder_->lines_at_end[robot.id], lines.size()) << robot.id;
      const auto last = nlohmann::json::parse(lines.back());
      if (robot.id == "left-2") {
        // Killed after its decision of the kill's cycle, all of it written.
        EXPECT_EQ(last["event"], "cycle_stats") << robot.id;
        EXPECT_EQ(last["cycle"], kKillCycle) << robot.id;
        continue;
      }
      // The others left by themselves at time_over.
      EXPECT_EQ(last["event"], "telemetry_end") << robot.id;
      EXPECT_EQ(nlohmann::json::parse(lines[lines.size() - 2]).value("reason", ""), "time_over")
          << robot.id;
      if (robot.side != rcss::Side::Left) {
        continue;
      }
      // Each robot of the side took the task in the decision after the
      // held cycle.
      const auto created = std::find_if(lines.begin(), lines.end(), [](const std::string& line) {
        const auto event = nlohmann::json::parse(line);
        return event["event"] == "task_state" && event["from"].is_null();
      });
      ASSERT_NE(created, lines.end()) << robot.id;
      EXPECT_EQ(nlohmann::json::parse(*created)["cycle"], kTaskCycle + 1) << robot.id;
    }
    std::map<std::string, std::vector<std::string>> telemetry;
    for (const auto& [robot, lines] : recorder_->telemetry) {
      telemetry[robot] = timeless(lines);
    }
    plays.push_back(std::move(telemetry));
    results.push_back(read_replayable(dir_).result);
    expect_no_process_left();
    runner_.reset();
  }
  fs::remove_all(first_dir);
  EXPECT_EQ(results[0], results[1]);
  ASSERT_EQ(plays[0].size(), 6U);
  for (const auto& [robot, lines] : plays[0]) {
    EXPECT_EQ(first_difference(lines, plays[1][robot]), "") << robot;
  }
}

// What a finished match's RCG says about the player types: the types of
// its header, the parameters, and each side's types in its last show.
struct LoggedTypes {
  std::vector<rcss::params::PlayerType> types;
  rcss::params::ServerParams server;
  rcss::params::PlayerParams player;
  std::map<std::pair<char, int>, int> shown;  // (side, unum) -> type
};

LoggedTypes logged_types(const fs::path& dir) {
  LoggedTypes logged;
  fs::path rcg;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".rcg") {
      rcg = entry.path();
    }
  }
  std::ifstream in(rcg);
  std::string line;
  std::string last_show;
  rcss::sexpr::ReadLimits limits;
  limits.max_bytes = 1 << 16;
  limits.max_nodes = 1 << 16;
  while (std::getline(in, line)) {
    if (line.rfind("(show ", 0) == 0) {
      last_show = line;
      continue;
    }
    auto value = rcss::sexpr::read_one(line, limits);
    if (!value) {
      continue;
    }
    if (value->head() == "player_type") {
      logged.types.push_back(*rcss::params::PlayerType::from_message(*value));
    } else if (value->head() == "server_param") {
      logged.server = *rcss::params::ServerParams::from_message(*value);
    } else if (value->head() == "player_param") {
      logged.player = *rcss::params::PlayerParams::from_message(*value);
    }
  }
  auto show = rcss::sexpr::read_one(last_show, limits);
  if (show) {
    // ((SIDE UNUM) TYPE STATE X Y …) after (show TIME (pm) (tm) ((b) …)).
    for (const auto& item : show->items()) {
      if (item.is_list() && item.size() > 1 && item[0].is_list() && item[0].size() == 2 &&
          (item[0][0].is_symbol("l") || item[0][0].is_symbol("r"))) {
        logged.shown[{item[0][0].text()[0], static_cast<int>(*item[0][1].as_int())}] =
            static_cast<int>(*item[1].as_int());
      }
    }
  }
  return logged;
}

// Issue 15: the online coach of a hamr-agent team chooses its types before
// the kick-off, by the coach's rule over the types this match's server
// drew; a team whose coach is off gets the server's assignment at the
// kick-off (goalie type 0, then 1, 2 by number).
TEST_F(RunnerTest, TheCoachChoosesTheTeamsTypesBeforeTheKickOff) {
  TeamConfig left;
  left.name = "HAMR";
  left.players = 3;
  TeamConfig right;
  right.name = "Plain";
  right.architecture = Architecture::Reactive;
  right.players = 3;
  right.coach = false;
  start(1, 3, {}, ServerKind::Embedded, left, right);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());

  const LoggedTypes logged = logged_types(dir_);
  ASSERT_EQ(logged.types.size(), static_cast<std::size_t>(logged.player.player_types));
  const auto expected =
      agent::coach::assign_types(logged.types, logged.server, logged.player, {1, 2, 3}, 1);
  ASSERT_EQ(expected.size(), 3U);
  for (const auto& choice : expected) {
    EXPECT_EQ(logged.shown.at({'l', choice.unum}), choice.type) << "left " << choice.unum;
  }
  // The rule's choice is not the server's own.
  EXPECT_NE(logged.shown.at({'l', 2}) * 100 + logged.shown.at({'l', 3}), 1 * 100 + 2);
  EXPECT_EQ(logged.shown.at({'r', 1}), 0);
  EXPECT_EQ(logged.shown.at({'r', 2}), 1);
  EXPECT_EQ(logged.shown.at({'r', 3}), 2);

  // The coach's report is the match's coach_types event, once, in words.
  std::string expected_text = "player types of HAMR (unum role type): ";
  for (const auto& choice : expected) {
    expected_text += (choice.unum == expected.front().unum ? "" : ", ") +
                     std::to_string(choice.unum) + " " +
                     std::string(agent::coach::to_string(choice.role)) + " " +
                     std::to_string(choice.type);
  }
  int reports = 0;
  for (const auto& [kind, text] : recorder_->logs) {
    if (kind == "coach_types") {
      ++reports;
      EXPECT_EQ(text, expected_text);
    }
  }
  EXPECT_EQ(reports, 1);
  EXPECT_TRUE(fs::exists(dir_ / "left-coach.log"));
  EXPECT_FALSE(fs::exists(dir_ / "right-coach.log"));
  expect_no_process_left();
}

TEST_F(RunnerTest, AnRcssserverBinaryPlaysWithoutASeedAndLogsItsStdout) {
  // Issue 9: such a server takes no seed (none is shown), and rcssserver
  // reports on stdout, which the manager dropped.
  start(3, 2, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  EXPECT_FALSE(runner_->info().seed);
  for (const MatchInfo& status : recorder_->statuses) {
    EXPECT_FALSE(status.seed);
  }
  std::ifstream log(dir_ / "server.log");
  const std::string server_log(std::istreambuf_iterator<char>(log), {});
  EXPECT_NE(server_log.find("Score: "), std::string::npos) << server_log;
  // No hamr::seed went to it: the banner names a seed it drew itself.
  EXPECT_EQ(server_log.find(", seed 11\n"), std::string::npos) << server_log;
  expect_no_process_left();
}

TEST_F(RunnerTest, OnRcssserverTheTrainersStartComesFiftyStoppedCyclesAfterTheLastJoin) {
  // HELIOS base, joining second, stood off the pitch at y = -37 when the
  // (start) came at once (4 stopped cycles after its join): it moves its
  // players only after its first cycles.
  start(3, 2, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  expect_kick_off_fifty_stopped_cycles_after_the_last_join(dir_);
  expect_no_process_left();
}

TEST_F(RunnerTest, InRealTimeHamrSimGetsTheStartFiftyStoppedCyclesAfterTheLastJoin) {
  // The last two of our robots to join stood off the pitch at an immediate
  // kick-off. Ten-millisecond steps (a monitor frame each) keep it short.
  synch_mode_ = false;
  start(1, 2, {{"server::simulator_step", "10"}});
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  expect_kick_off_fifty_stopped_cycles_after_the_last_join(dir_);
  expect_no_process_left();
}

TEST_F(RunnerTest, AnRcssserverGetsItsOwnConfigurationFolderAndTheLoopbackLibrary) {
  // It would write ~/.rcssserver (or "~/" in its working directory when
  // USER is unset), and it binds 0.0.0.0 (docs/rcssserver.md).
  write_fake_rcssserver("env > server-env.txt\nexec '" HAMR_SIM_PATH "' \"$@\"");
  start(2, 1, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  std::ifstream env_file(dir_ / "server-env.txt");
  const std::string env(std::istreambuf_iterator<char>(env_file), {});
  EXPECT_NE(env.find("RCSS_CONF_DIR=" + (dir_ / "rcssserver-conf").string() + "\n"),
            std::string::npos)
      << env;
  EXPECT_NE(env.find("LD_PRELOAD=" HAMR_LOOPBACK_BIND_PATH), std::string::npos) << env;
  expect_no_process_left();
}

TEST_F(RunnerTest, AnRcssserverThatGivesUpOnASilentClientFailsTheMatchSayingSo) {
  // rcssserver's own words on stderr, as it writes them when a client stops
  // answering in synch mode (20 cycles of 1.25 s, here three and the end).
  write_fake_rcssserver(
      "echo 'Simulator Random Seed: 1798093572'\n"
      "for cycle in 325 326 327; do echo \"Someone missed a cycle at $cycle\" >&2; done\n"
      "echo 'Waiting too long for clients! Exiting' >&2");
  start(2, 1, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  EXPECT_NE(runner_->info().error.value_or("").find("silent client"), std::string::npos)
      << runner_->info().error.value_or("");
  std::map<std::string, std::string> logs(recorder_->logs.begin(), recorder_->logs.end());
  EXPECT_EQ(logs["server_seed"], "rcssserver chose its own random seed 1798093572");
  // No robot had joined: none of ours was the silent one.
  EXPECT_NE(logs["clients_silent"].find("cycles 325 to 327"), std::string::npos)
      << logs["clients_silent"];
  EXPECT_NE(logs["clients_silent"].find("no robot of ours is silent"), std::string::npos)
      << logs["clients_silent"];
  expect_no_process_left();
}

TEST_F(RunnerTest, RcssserversGameOverAndScoreEndTheMatchWhateverTheMonitorSaw) {
  // Under load the monitor's last frames (time_over, the last goal) trail
  // the server's exit; its own "Game Over" and results decide, as
  // rcssserver writes them (here after a short hamr-sim match, with a
  // score the frames never showed).
  write_fake_rcssserver("'" HAMR_SIM_PATH "' \"$@\" > /dev/null\n"
                        "echo 'Game Over. Exiting...'\n"
                        "printf '\\tScore: 7 - 3\\n '");
  start(2, 1, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  EXPECT_EQ(runner_->info().left_score, 7);
  EXPECT_EQ(runner_->info().right_score, 3);
  expect_no_process_left();
}

TEST_F(RunnerTest, AnOptionRcssserverDoesNotTakeFailsTheMatchNamingIt) {
  // rcssserver's words for a hamr-sim option such as the one start() adds.
  write_fake_rcssserver(
      "echo 'cmd line args: 1: error: while parsing \"server::synch_timeout_ms\"' >&2\n"
      "echo \"cmd line args: 1: error: 'server' has no parameter called 'synch_timeout_ms'\" >&2\n"
      "exit 1");
  start(2, 1, {}, ServerKind::Rcssserver);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  EXPECT_EQ(runner_->info().error.value_or(""),
            "rcssserver refused its command line: 'server' has no parameter called "
            "'synch_timeout_ms' (exit code 1; server.log has the rest)");
  expect_no_process_left();
}

TEST_F(RunnerTest, AServerThatRefusesTheTrainerFailsTheMatchOnce) {
  // Without a coach mode the trainer's (start) never arrives: the match
  // used to stay running at cycle 0 while the refusal was logged 201 times.
  start(30, 2, {{"server::coach_w_referee", "false"}});
  ASSERT_TRUE(run_until_status(MatchStatus::Failed, 10s)) << to_string(runner_->info().status);
  ASSERT_TRUE(run_until_done());
  const MatchInfo info = runner_->info();
  ASSERT_TRUE(info.error);
  EXPECT_NE(info.error->find("(error connected_offline_coach_without_coach_mode)"),
            std::string::npos)
      << *info.error;
  EXPECT_NE(info.error->find("server::coach_w_referee=true"), std::string::npos) << *info.error;
  const auto failures = std::count_if(
      recorder_->statuses.begin(), recorder_->statuses.end(),
      [](const MatchInfo& m) { return m.status == MatchStatus::Failed; });
  EXPECT_EQ(failures, 1);
  const auto refusals = std::count_if(
      recorder_->logs.begin(), recorder_->logs.end(), [](const auto& entry) {
        return entry.second.find("without_coach_mode") != std::string::npos;
      });
  EXPECT_EQ(refusals, 0) << "the refusal is the match's error, not a log line per hello";
  expect_no_process_left();
}

TEST_F(RunnerTest, AKilledRobotIsRecordedAndTheMatchGoesOn) {
  // Long enough to be still running when the kill has been seen: a 4 s
  // half ended first in 3 of 20 runs, and the commands after the kill were
  // refused as match.not_running.
  start(20);
  ASSERT_TRUE(run_until(io_, [&] { return runner_->info().cycle > 10; }, 60s));
  auto killed = runner_->kill_robot("left-2");
  ASSERT_TRUE(killed) << killed.error().message << "; " << describe("left-2");
  EXPECT_EQ(runner_->kill_robot("left-9").error().code, MatchError::Code::RobotNotFound);
  ASSERT_TRUE(run_until(io_, [&] {
    return runner_->robot("left-2")->state == RobotState::Killed;
  }));
  const RobotInfo robot = *runner_->robot("left-2");
  EXPECT_TRUE(robot.killed_by_request);
  ASSERT_TRUE(robot.exit);
  EXPECT_EQ(robot.exit->signal, SIGKILL);
  EXPECT_GT(robot.exit->cycle, 10);
  EXPECT_FALSE(robot.pid);
  EXPECT_EQ(runner_->kill_robot("left-2").error().code, MatchError::Code::RobotNotRunning);
  EXPECT_EQ(runner_->send_control("left-2", R"({"type":"shutdown"})").error().code,
            MatchError::Code::RobotNotRunning);
  // The server dropped it (disconnect_player): it leaves the field.
  ASSERT_TRUE(run_until(io_, [&] { return recorder_->last_frame.players.size() == 3; }));
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  expect_no_process_left();
}

TEST_F(RunnerTest, RobotCommandsWhileStartingAreRefusedAsRobotNotRunning) {
  start(30);
  // The runner has not run a handler yet: no robot has a process.
  const auto killed = runner_->kill_robot("right-2");
  ASSERT_FALSE(killed);
  EXPECT_EQ(killed.error().code, MatchError::Code::RobotNotRunning);
  EXPECT_NE(killed.error().message.find("right-2"), std::string::npos) << killed.error().message;
  EXPECT_NE(killed.error().message.find("starting"), std::string::npos) << killed.error().message;
  const auto restarted = runner_->restart_robot("right-2");
  ASSERT_FALSE(restarted);
  EXPECT_EQ(restarted.error().code, MatchError::Code::RobotNotRunning);
  EXPECT_NE(restarted.error().message.find("starting"), std::string::npos)
      << restarted.error().message;
  runner_->stop();
  ASSERT_TRUE(run_until_done());
  EXPECT_EQ(runner_->info().status, MatchStatus::Stopped);
}

TEST_F(RunnerTest, ARestartedRobotPlaysAgain) {
  // Long enough for stoppages (kick-ins, half time) if the kick-off is
  // taken before the new robot's reconnect arrives.
  start(10);
  ASSERT_TRUE(run_until_status(MatchStatus::Running));
  const std::size_t lines_before = recorder_->telemetry["right-2"].size();
  // Restarting a live robot kills it first. Right after the kick-off call
  // the play mode is still kick_off_l, when servers accept a reconnect.
  auto restarted = runner_->restart_robot("right-2");
  ASSERT_TRUE(restarted) << restarted.error().message;
  EXPECT_EQ(restarted->restarts, 1);
  ASSERT_TRUE(run_until(io_, [&] {
    return std::any_of(recorder_->processes.begin(), recorder_->processes.end(),
                       [](const RobotInfo& r) {
                         return r.id == "right-2" && r.state == RobotState::Killed &&
                                r.killed_by_request;
                       });
  }));
  ASSERT_TRUE(run_until(io_, [&] {
    return runner_->robot("right-2")->state == RobotState::Running;
  }, 30s)) << describe("right-2");
  ASSERT_TRUE(run_until(io_, [&] { return recorder_->last_frame.players.size() == 4; }));
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  const RobotInfo robot = *runner_->robot("right-2");
  EXPECT_EQ(robot.restarts, 1);
  EXPECT_EQ(robot.state, RobotState::Exited);
  EXPECT_EQ(robot.exit->code, 0);
  // The new process played through the match to its end (it leaves at
  // time_over, or on the SIGTERM of a runner whose server left first).
  const auto& lines = recorder_->telemetry["right-2"];
  ASSERT_GT(lines.size(), lines_before);
  int last_cycle = 0;
  for (std::size_t i = lines_before; i < lines.size(); ++i) {
    last_cycle = std::max(last_cycle, nlohmann::json::parse(lines[i]).value("cycle", 0));
  }
  EXPECT_GE(last_cycle, 2 * 100 - 5);
  const auto last = nlohmann::json::parse(lines.back());
  EXPECT_EQ(last["event"], "telemetry_end");
  expect_no_process_left();
}

TEST_F(RunnerTest, ARestartDuringPlayWaitsForTheNextStoppage) {
  // Issue 9: the servers refuse a reconnect during play_on, and the runner
  // used to start the robot again every 20 ms until the next stoppage (40
  // exits with code 3 per restart), accepting every further restart.
  start(20);
  ASSERT_TRUE(run_until(io_, [&] { return runner_->info().play_mode == "play_on"; }, 60s));
  // Nothing runs between the test's io_context runs: the runner is in play_on.
  auto restarted = runner_->restart_robot("right-2");
  ASSERT_TRUE(restarted) << restarted.error().message;
  ASSERT_TRUE(restarted->restart_pending);
  EXPECT_NE(restarted->restart_pending->find("play_on"), std::string::npos)
      << *restarted->restart_pending;
  const int stoppages_before = recorder_->stoppages;
  const std::size_t processes_before = recorder_->processes.size();
  const auto again = runner_->restart_robot("right-2");
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, MatchError::Code::RestartPending);
  EXPECT_EQ(runner_->robot("right-2")->restarts, 1);
  // Until the new process plays (Running comes with its first line).
  ASSERT_TRUE(run_until(io_, [&] {
    return std::any_of(recorder_->processes.begin() + static_cast<long>(processes_before),
                       recorder_->processes.end(), [](const RobotInfo& r) {
                         return r.id == "right-2" && r.state == RobotState::Running;
                       });
  }, 60s)) << describe("right-2");
  ASSERT_EQ(recorder_->pending.size(), 1U);
  EXPECT_EQ(recorder_->pending[0].restart_pending, restarted->restart_pending);
  // The old process's exit still says the restart waits; each start came in
  // a stoppage of its own.
  int starts = 0;
  int refused = 0;
  bool killed_while_pending = false;
  for (std::size_t i = processes_before; i < recorder_->processes.size(); ++i) {
    const RobotInfo& robot = recorder_->processes[i];
    if (robot.id != "right-2") {
      continue;
    }
    if (robot.state == RobotState::Killed && robot.restart_pending) {
      killed_while_pending = true;
    }
    if (robot.state == RobotState::Starting) {
      ++starts;
      EXPECT_FALSE(robot.restart_pending);
    }
    if (robot.exit && robot.exit->code == 3) {
      ++refused;
      EXPECT_TRUE(robot.restart_pending);
    }
  }
  EXPECT_TRUE(killed_while_pending);
  EXPECT_GE(starts, 1);
  EXPECT_LE(starts, recorder_->stoppages - stoppages_before) << refused << " refused";
  EXPECT_EQ(starts, refused + 1);
  EXPECT_FALSE(runner_->robot("right-2")->restart_pending);
  runner_->stop();
  ASSERT_TRUE(run_until_done());
}

TEST_F(RunnerTest, TheServersDeathFailsTheMatchAndKillsEveryRobot) {
  start(30);
  ASSERT_TRUE(run_until_status(MatchStatus::Running));
  ASSERT_NE(recorder_->server_pid, 0);
  ASSERT_EQ(::kill(recorder_->server_pid, SIGKILL), 0);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  const MatchInfo info = runner_->info();
  ASSERT_TRUE(info.error);
  EXPECT_NE(info.error->find("signal 9"), std::string::npos) << *info.error;
  for (const RobotInfo& robot : runner_->robots()) {
    EXPECT_NE(robot.state, RobotState::Running) << robot.id;
    EXPECT_FALSE(robot.pid) << robot.id;
  }
  expect_no_process_left();
  EXPECT_EQ(runner_->restart_robot("left-1").error().code, MatchError::Code::NotRunning);
}

TEST_F(RunnerTest, StopEndsEveryProcess) {
  start(30);
  ASSERT_TRUE(run_until_status(MatchStatus::Running));
  EXPECT_EQ(runner_->send_control_side(rcss::Side::Left, R"({"type":"set_goal","kind":"formation","name":"4-3-3"})")
                .value_or(-1),
            2);
  runner_->stop();
  EXPECT_EQ(runner_->kill_robot("left-1").error().code, MatchError::Code::NotRunning);
  ASSERT_TRUE(run_until_done());
  EXPECT_EQ(runner_->info().status, MatchStatus::Stopped);
  EXPECT_TRUE(runner_->info().ended_at);
  EXPECT_EQ(recorder_->last_status(), MatchStatus::Stopped);
  for (const RobotInfo& robot : runner_->robots()) {
    EXPECT_NE(robot.state, RobotState::Running) << robot.id;
  }
  expect_no_process_left();
}

TEST_F(RunnerTest, NoFreePortBlockIsBusy) {
  std::vector<supervisor::PortLease> held;
  while (auto lease = pool_->lease()) {
    held.push_back(std::move(*lease));
  }
  MatchConfig config;
  RunnerOptions options{HAMR_SIM_PATH, HAMR_AGENT_PATH, dir_, 20s, 2s};
  runner_ = MatchRunner::create(io_, 2, config, options, pool_.get(), recorder_);
  auto started = runner_->start();
  ASSERT_FALSE(started);
  EXPECT_EQ(started.error().code, MatchError::Code::Busy);
  EXPECT_EQ(runner_->info().status, MatchStatus::Failed);
}

// The suite's external team (issue 12): hamr-test-team started in the
// background by a script, as HELIOS base's start.sh starts its players.
TeamConfig external_team(int players) {
  TeamConfig team;
  team.name = "Scripted";
  team.players = players;
  team.command = TeamCommand{{"/bin/sh", HAMR_TEST_TEAM_START, HAMR_TEST_TEAM_PATH, "{team}",
                              "{port}", std::to_string(players)},
                             "",
                             {},
                             "scripted"};
  return team;
}

// Whether any process of group `group` is left.
bool group_exists(pid_t group) { return ::kill(-group, 0) == 0 || errno != ESRCH; }

TEST_F(RunnerTest, PlaysAgainstAnExternalTeamKnownFromItsFrames) {
  start(5, 2, {}, ServerKind::Embedded, std::nullopt, external_team(2));
  ASSERT_TRUE(run_until_status(MatchStatus::Running)) << runner_->info().error.value_or("");
  // Its robots are the frames' players: on the pitch, with a position, and
  // the command's group as their process.
  const auto robot = runner_->robot("right-2");
  ASSERT_TRUE(robot);
  EXPECT_EQ(robot->state, RobotState::Running);
  EXPECT_EQ(robot->team, "Scripted");
  ASSERT_TRUE(robot->position);
  ASSERT_TRUE(robot->pid);
  const pid_t group = *robot->pid;
  EXPECT_EQ(robot->log, dir_ / "right-team.log");
  // Restarts and tasks are refused, with the reason.
  const auto restart = runner_->restart_robot("right-1");
  ASSERT_FALSE(restart);
  EXPECT_EQ(restart.error().code, MatchError::Code::ExternalTeam);
  EXPECT_NE(restart.error().message.find("cannot be restarted"), std::string::npos);
  const auto control = runner_->takes_control(rcss::Side::Right);
  ASSERT_FALSE(control);
  EXPECT_EQ(control.error().code, MatchError::Code::ExternalTeam);
  EXPECT_TRUE(runner_->takes_control(rcss::Side::Left));
  EXPECT_FALSE(runner_->send_control_side(rcss::Side::Right, R"({"type":"shutdown"})"));
  // A kill is the trainer's disconnect_player: the robot is gone from the
  // frames and recorded as killed on request.
  ASSERT_TRUE(runner_->kill_robot("right-2"));
  ASSERT_TRUE(run_until(io_, [&] {
    return runner_->robot("right-2")->state == RobotState::Killed;
  }, 30s)) << describe("right-2");
  EXPECT_TRUE(runner_->robot("right-2")->killed_by_request);
  EXPECT_EQ(runner_->robot("right-1")->state, RobotState::Running);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  // The observer heard the kill (what the manager records).
  EXPECT_TRUE(std::any_of(recorder_->processes.begin(), recorder_->processes.end(),
                          [](const RobotInfo& r) {
                            return r.id == "right-2" && r.state == RobotState::Killed &&
                                   r.killed_by_request;
                          }));
  // The whole group is gone at the end, and its output is in the match folder.
  EXPECT_FALSE(group_exists(group));
  std::ifstream log(dir_ / "right-team.log");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(log), {}).find("started Scripted"),
            std::string::npos);
  expect_no_process_left();
}

TEST_F(RunnerTest, AnExternalTeamGetsTheKickOffHoldAndKeepsPrintingAfterItsCommandExited) {
  // Issue 12. HELIOS base's coach picks its player types in the stopped
  // cycles before the kick-off, which the trainer's (start) at once denied
  // it; and its players, left in the background by start.sh, print on
  // stdout all match long, which killed each of them with SIGPIPE once the
  // manager stopped reading the command's stdout at its exit (with the
  // hold, HELIOS went still at its coach's first substitution). The test
  // team prints at half time; the hold at cycle 10 keeps the match until
  // the command's exit is reported, so that line comes after it.
  holds_ = {10};
  start(5, 2, {{"server::synch_timeout_ms", "10000"}}, ServerKind::Embedded, std::nullopt,
        external_team(2));
  ASSERT_TRUE(run_until(io_, [&] {
    const bool exited = std::any_of(recorder_->logs.begin(), recorder_->logs.end(),
                                    [](const auto& log) {
                                      return log.first == "team_command_exited";
                                    });
    return exited && runner_->info().cycle >= 10;
  }, 30s)) << runner_->info().error.value_or("");
  runner_->release_hold(10);
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  // hamr-sim kicked off by itself, 50 stopped cycles after the last join.
  for (const auto& [kind, text] : recorder_->logs) {
    EXPECT_NE(text, "(ok start)") << kind;
  }
  const Replayable played = read_replayable(dir_);
  const auto kick_off = std::find_if(played.text_log.begin(), played.text_log.end(),
                                     [](const std::string& line) {
                                       return line.find("(referee kick_off_") != std::string::npos;
                                     });
  ASSERT_NE(kick_off, played.text_log.end());
  EXPECT_TRUE(kick_off->starts_with("0,")) << *kick_off;
  EXPECT_GE(std::stoi(kick_off->substr(2)), 50) << *kick_off;
  // Its players lived to write their half-time line into the match folder.
  std::ifstream log(dir_ / "right-team.log");
  const std::string team_log(std::istreambuf_iterator<char>(log), {});
  EXPECT_NE(team_log.find("Scripted: half_time at cycle"), std::string::npos) << team_log;
  expect_no_process_left();
}

TEST_F(RunnerTest, OnRcssserverAnExternalTeamsPlayerCannotBeKilledAlone) {
  // rcssserver has no disconnect_player (it answers unknown_command), and
  // the team's players are one command's: the kill is refused, not lost
  // (hamr-sim stands in for rcssserver here).
  start(2, 1, {}, ServerKind::Rcssserver, std::nullopt, external_team(1));
  ASSERT_TRUE(run_until_status(MatchStatus::Running)) << runner_->info().error.value_or("");
  const auto kill = runner_->kill_robot("right-1");
  ASSERT_FALSE(kill);
  EXPECT_EQ(kill.error().code, MatchError::Code::ExternalTeam);
  EXPECT_NE(kill.error().message.find("no disconnect_player"), std::string::npos)
      << kill.error().message;
  EXPECT_EQ(runner_->robot("right-1")->state, RobotState::Running);
  // A hamr-agent robot is still killed: its process, not the trainer.
  ASSERT_TRUE(runner_->kill_robot("left-1"));
  ASSERT_TRUE(run_until_status(MatchStatus::Finished)) << runner_->info().error.value_or("");
  ASSERT_TRUE(run_until_done());
  EXPECT_EQ(runner_->robot("left-1")->state, RobotState::Killed);
  // No disconnect_player went to the server: no unknown_command answer.
  for (const auto& [kind, text] : recorder_->logs) {
    EXPECT_EQ(text.find("disconnect"), std::string::npos) << kind << ": " << text;
  }
  expect_no_process_left();
}

TEST_F(RunnerTest, AnExternalTeamWhoseCommandDoesNotExistFailsTheMatch) {
  TeamConfig missing = external_team(2);
  missing.command->argv = {"/nonexistent/start.sh", "-t", "{team}"};
  start(3, 2, {}, ServerKind::Embedded, std::nullopt, missing);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  const auto error = runner_->info().error.value_or("");
  EXPECT_NE(error.find("cannot start team Scripted (/nonexistent/start.sh)"), std::string::npos)
      << error;
  expect_no_process_left();
}

TEST_F(RunnerTest, AnExternalTeamWhoseCommandExitsAtOnceFailsTheMatch) {
  TeamConfig quits = external_team(2);
  quits.command->argv = {"/bin/sh", "-c", "echo no players here; exit 3"};
  start(3, 2, {}, ServerKind::Embedded, std::nullopt, quits);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  const auto error = runner_->info().error.value_or("");
  EXPECT_NE(error.find("team Scripted's command exited before its players were on the pitch "
                       "(exit code 3; see right-team.log)"),
            std::string::npos)
      << error;
  expect_no_process_left();
}

TEST_F(RunnerTest, AnExternalTeamThatLeavesNothingRunningFailsTheMatch) {
  TeamConfig quits = external_team(2);
  quits.command->argv = {"/bin/true"};
  start(3, 2, {}, ServerKind::Embedded, std::nullopt, quits);
  ASSERT_TRUE(run_until_status(MatchStatus::Failed));
  ASSERT_TRUE(run_until_done());
  const auto error = runner_->info().error.value_or("");
  EXPECT_NE(error.find("team Scripted left no process running"), std::string::npos) << error;
  expect_no_process_left();
}

}  // namespace
}  // namespace hamr::server::match
