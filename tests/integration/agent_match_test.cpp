// HAMR robots on hamr-sim: 11 hamr-agent processes against the scripted
// test team, in synchronous mode, over loopback UDP. The robots' telemetry
// (stdout) is read while the match runs; control lines go through a FIFO
// per robot (--control).
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/child_process.hpp"

namespace hamr::integration {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using test_support::ChildProcess;
namespace fs = std::filesystem;

constexpr int kTeamSize = 11;

struct Robot {
  std::optional<ChildProcess> process;
  int control = -1;
  std::vector<json> events;
  bool closed = false;
  bool killed = false;
  int exit_status = -1;
};

// One match: hamr-sim, 11 robots of team HAMR (left, goalie first), the
// test team Beta (right). `on_event(robot, event)` sees every telemetry
// event as it arrives and may write control lines or kill robots.
class AgentMatch {
 public:
  AgentMatch(std::string name, int half_time, int seed, std::string arch = "hamr",
             std::vector<std::string> sim_options = {})
      : arch_(std::move(arch)), sim_options_(std::move(sim_options)), dir_(fs::temp_directory_path() /
      ("hamr-agent-match-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    half_time_ = half_time;
    seed_ = seed;
  }
  ~AgentMatch() {
    for (auto& robot : robots_) {
      if (robot.control >= 0) {
        ::close(robot.control);
      }
    }
    fs::remove_all(dir_);
  }

  std::function<void(int, const json&)> on_event;

  // Plays the match; false (with a test failure) when something could not
  // start.
  bool play() {
    std::vector<std::string> sim_argv = {HAMR_SIM_PATH, "server::synch_mode=true", "server::auto_mode=true", "server::port=0",
         "server::coach_port=0", "server::olcoach_port=0",
         "server::half_time=" + std::to_string(half_time_), "server::nr_extra_halfs=0",
         "server::penalty_shoot_outs=false", "server::kick_off_wait=10",
         "server::game_over_wait=1", "server::game_log_dir=" + dir_.string(),
         "server::text_log_dir=" + dir_.string(), "server::game_log_dated=false",
         "server::text_log_dated=false", "server::synch_timeout_ms=2000",
         "hamr::seed=" + std::to_string(seed_)};
    sim_argv.insert(sim_argv.end(), sim_options_.begin(), sim_options_.end());
    start(sim_, sim_argv);
    if (!sim_) {
      ADD_FAILURE() << "cannot start " << HAMR_SIM_PATH;
      return false;
    }
    const auto banner = sim_->read_line(milliseconds(10000));
    if (!banner || banner->find("players on port ") == std::string::npos) {
      ADD_FAILURE() << "no banner from hamr-sim";
      return false;
    }
    const std::string port =
        std::to_string(std::stoi(banner->substr(banner->find("players on port ") + 16)));
    robots_.resize(kTeamSize);
    for (int n = 1; n <= kTeamSize; ++n) {
      Robot& robot = robots_[static_cast<std::size_t>(n - 1)];
      const auto fifo = dir_ / ("control-" + std::to_string(n));
      ::mkfifo(fifo.c_str(), 0600);
      // Read-write, so neither side blocks on open and the robot never sees
      // end of file while we live.
      robot.control = ::open(fifo.c_str(), O_RDWR | O_CLOEXEC);
      std::vector<std::string> argv = {HAMR_AGENT_PATH, "--port", port, "--team", "HAMR",
                                       "--seed", std::to_string(seed_ + n), "--arch", arch_,
                                       "--control",
                                       fifo.string(), "--log-level", "warn"};
      if (n == 1) {
        argv.push_back("--goalie");
      }
      start(robot.process, argv);
      if (!robot.process) {
        ADD_FAILURE() << "cannot start " << HAMR_AGENT_PATH;
        return false;
      }
      // Wait for the server to take it, so robot n is uniform number n.
      const std::string connected = "(HAMR " + std::to_string(n) + ") connected";
      bool joined = false;
      while (auto line = sim_->read_line(milliseconds(10000))) {
        if (line->find(connected) != std::string::npos) {
          joined = true;
          break;
        }
      }
      if (!joined) {
        ADD_FAILURE() << "robot " << n << " did not connect";
        return false;
      }
    }
    start(beta_, {HAMR_TEST_TEAM_PATH, "Beta", port});
    if (!beta_) {
      ADD_FAILURE() << "cannot start " << HAMR_TEST_TEAM_PATH;
      return false;
    }
    // Drain every robot's telemetry until all of them closed stdout.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
    while (std::chrono::steady_clock::now() < deadline) {
      bool open = false;
      for (int n = 1; n <= kTeamSize; ++n) {
        Robot& robot = robots_[static_cast<std::size_t>(n - 1)];
        if (robot.closed) {
          continue;
        }
        open = true;
        // A short receive wait per robot: the pipes are drained in turn, so
        // no robot's telemetry writer ever blocks for long.
        for (int burst = 0; burst < 64; ++burst) {
          auto line = robot.process->read_line(milliseconds(burst == 0 ? 2 : 0));
          if (!line) {
            if (robot.process->wait(milliseconds(0))) {
              const std::string rest = robot.process->read_rest(milliseconds(200));
              std::size_t start = 0;
              while (start < rest.size()) {
                const auto end = rest.find('\n', start);
                take(n, rest.substr(start, end - start));
                if (end == std::string::npos) {
                  break;
                }
                start = end + 1;
              }
              robot.closed = true;
            }
            break;
          }
          take(n, *line);
        }
      }
      if (!open) {
        break;
      }
    }
    sim_status_ = sim_->wait(milliseconds(20000)).value_or(-1);
    sim_stdout_ = sim_->read_rest(milliseconds(100));
    beta_status_ = beta_->wait(milliseconds(10000)).value_or(-1);
    for (auto& robot : robots_) {
      robot.exit_status = robot.process->wait(milliseconds(5000)).value_or(-1);
    }
    for (const auto& entry : fs::directory_iterator(dir_)) {
      if (entry.path().extension() == ".json") {
        std::ifstream in(entry.path());
        result_ = json::parse(std::string(std::istreambuf_iterator<char>(in), {}), nullptr, false);
      }
    }
    return true;
  }

  // Writes one control line to robot `n`.
  void control(int n, const std::string& line) {
    const std::string text = line + "\n";
    ASSERT_EQ(::write(robots_[static_cast<std::size_t>(n - 1)].control, text.data(), text.size()),
              static_cast<ssize_t>(text.size()));
  }
  void control_all(const std::string& line) {
    for (int n = 1; n <= kTeamSize; ++n) {
      if (!robots_[static_cast<std::size_t>(n - 1)].killed) {
        control(n, line);
      }
    }
  }
  void kill(int n) {
    Robot& robot = robots_[static_cast<std::size_t>(n - 1)];
    robot.killed = true;
    robot.process->signal(SIGKILL);
  }

  [[nodiscard]] const Robot& robot(int n) const { return robots_[static_cast<std::size_t>(n - 1)]; }
  [[nodiscard]] const json& result() const { return result_; }
  [[nodiscard]] int sim_status() const { return sim_status_; }
  [[nodiscard]] int beta_status() const { return beta_status_; }
  [[nodiscard]] const std::string& sim_stdout() const { return sim_stdout_; }

 private:
  // ChildProcess moves but does not assign: construct in place.
  static void start(std::optional<ChildProcess>& slot, const std::vector<std::string>& argv) {
    if (auto spawned = ChildProcess::spawn(argv)) {
      slot.emplace(std::move(*spawned));
    }
  }

  void take(int n, const std::string& line) {
    if (line.empty()) {
      return;
    }
    json event = json::parse(line, nullptr, false);
    if (event.is_discarded()) {
      ADD_FAILURE() << "robot " << n << " wrote a line that is not JSON: " << line;
      return;
    }
    robots_[static_cast<std::size_t>(n - 1)].events.push_back(event);
    if (on_event) {
      on_event(n, event);
    }
  }

  std::string arch_;
  std::vector<std::string> sim_options_;
  fs::path dir_;
  int half_time_ = 30;
  int seed_ = 1;
  std::optional<ChildProcess> sim_;
  std::optional<ChildProcess> beta_;
  std::vector<Robot> robots_;
  json result_;
  int sim_status_ = -1;
  int beta_status_ = -1;
  std::string sim_stdout_;
};

// Every robot's stream ends with telemetry_end, whose `sent` is the number
// of events before it.
void expect_complete_telemetry(const Robot& robot, int n) {
  ASSERT_FALSE(robot.events.empty()) << "robot " << n;
  const json& end = robot.events.back();
  ASSERT_EQ(end["event"], "telemetry_end") << "robot " << n;
  EXPECT_EQ(end["sent"].get<std::size_t>(), robot.events.size() - 1) << "robot " << n;
  EXPECT_EQ(end["robot"], n);
}

std::string exit_reason(const Robot& robot) {
  for (auto it = robot.events.rbegin(); it != robot.events.rend(); ++it) {
    if ((*it)["event"] == "exit") {
      return (*it)["reason"];
    }
  }
  return "";
}

TEST(AgentMatchTest, ElevenRobotsPlayTheTestTeamToTimeOverAndAccountForEveryEvent) {
  AgentMatch match("full", 30, 5);
  ASSERT_TRUE(match.play());
  EXPECT_EQ(match.sim_status(), 0) << match.sim_stdout();
  EXPECT_EQ(match.beta_status(), 0);
  ASSERT_TRUE(match.result().is_object()) << match.sim_stdout();
  EXPECT_EQ(match.result()["cycles"], 600);
  EXPECT_EQ(match.result()["left"]["name"], "HAMR");
  const int ours = match.result()["left"]["score"];
  const int theirs = match.result()["right"]["score"];
  EXPECT_GT(ours, theirs) << "HAMR " << ours << " - " << theirs << " Beta";
  EXPECT_GT(match.result()["left"]["says"].get<int>(), 600);
  for (int n = 1; n <= kTeamSize; ++n) {
    const Robot& robot = match.robot(n);
    EXPECT_EQ(robot.exit_status, 0) << "robot " << n;
    EXPECT_EQ(exit_reason(robot), "time_over") << "robot " << n;
    expect_complete_telemetry(robot, n);
    std::set<std::string> kinds;
    for (const auto& event : robot.events) {
      kinds.insert(event["event"].get<std::string>());
    }
    for (const char* kind : {"cycle_stats", "say", "heard", "play"}) {
      EXPECT_TRUE(kinds.contains(kind)) << "robot " << n << " sent no " << kind;
    }
  }
}

// What one robot's telemetry said about one task.
struct TaskView {
  std::optional<int> queued;
  bool bid = false;
  // Every award, in order: cycle and assignees.
  std::vector<std::pair<int, std::vector<int>>> awards;
  std::string state;
  std::string reason;
  std::optional<int> silent_noticed;
};

std::vector<int> latest_assignees(const TaskView& view) {
  return view.awards.empty() ? std::vector<int>{} : view.awards.back().second;
}

// Issue 3's auction evidence, on the reactive deciding layers under the
// HAMR Coordinator (this test is about the auction, not the plays), with
// hearing across the whole pitch so only the hear capacity (one team-mate a
// cycle) limits what a robot hears. Task 1 (mark opponent 9) must be bid for
// by every robot, awarded to one robot at a time with every robot seeing the
// same awards (a re-award follows only a reported failure), and completed by
// its holder. Task 2 (guard a spot 11 m beyond the touch line for 30
// cycles: its first holder needs far longer than the few cycles the test
// takes to react) is injected once every robot saw task 1 completed; once
// every robot agrees on its one holder and has it underway, the holder is
// SIGKILLed, and every survivor must notice its silence and award task 2 to
// the same single other robot, which keeps it underway or completes it.
// Every step waits on telemetry lines.
TEST(AgentMatchTest, AnInjectedMarkTaskIsAwardedToOneRobotDoneAndReawardedWhenItsRobotDies) {
  // 2 × 1000 cycles: a mark of a ball chaser (30 cycles within 3 m) can take
  // several hundred.
  AgentMatch match("task", 100, 9, "reactive", {"server::audio_cut_dist=200"});
  std::map<int, std::map<int, TaskView>> views;  // robot → task → view
  bool injected = false;
  bool second_injected = false;
  std::optional<int> victim;
  int latest_cycle = 0;
  int kill_cycle = -1;
  const auto all_robots = [&](int task, const std::function<bool(const TaskView&)>& test) {
    for (int n = 1; n <= kTeamSize; ++n) {
      if (victim && n == *victim) {
        continue;
      }
      const auto robot = views.find(n);
      if (robot == views.end() || !robot->second.contains(task) || !test(robot->second[task])) {
        return false;
      }
    }
    return true;
  };
  match.on_event = [&](int n, const json& event) {
    const std::string kind = event["event"];
    const int cycle = event["cycle"];
    latest_cycle = std::max(latest_cycle, cycle);
    if (!injected && kind == "cycle_stats" && cycle >= 20) {
      injected = true;
      match.control_all(
          R"({"type":"inject_task","id":1,"kind":"mark","params":{"unum":9},"priority":1})");
    }
    if (!event.contains("task") || !event["task"].is_number()) {
      return;
    }
    const int task = event["task"];
    TaskView& view = views[n][task];
    if (kind == "bid" && event["own"] == true) {
      view.bid = true;
    } else if (kind == "award") {
      view.awards.emplace_back(cycle, event["assignees"].get<std::vector<int>>());
    } else if (kind == "task_state") {
      view.state = event["to"];
      view.reason = event["reason"];
      if (view.state == "queued") {
        view.queued = cycle;
      }
      if (victim && task == 2 && view.reason == "assignee " + std::to_string(*victim) + " silent") {
        view.silent_noticed = cycle;
      }
    } else {
      return;
    }
    if (!second_injected &&
        all_robots(1, [](const TaskView& v) { return v.state == "completed"; })) {
      second_injected = true;
      match.control_all(
          R"({"type":"inject_task","id":2,"kind":"guard","params":{"x":0,"y":45,"radius":2}})");
    }
    if (second_injected && !victim) {
      const auto holder = latest_assignees(views[n][2]);
      if (holder.size() == 1 && all_robots(2, [&](const TaskView& v) {
            return v.state == "underway" && latest_assignees(v) == holder;
          })) {
        victim = holder.front();
        kill_cycle = latest_cycle;
        match.kill(*victim);
      }
    }
  };
  ASSERT_TRUE(match.play());
  EXPECT_EQ(match.sim_status(), 0) << match.sim_stdout();
  ASSERT_TRUE(injected);

  // Task 1: bid for by every robot; every robot saw the same awards in the
  // same order, each to one robot (a holder that loses sight of the
  // opponent for 100 cycles fails it, and the task is awarded again);
  // completed by the last holder.
  ASSERT_TRUE(views[1].contains(1)) << "robot 1 never saw task 1";
  std::vector<std::vector<int>> awards;
  for (const auto& [cycle, assignees] : views[1][1].awards) {
    awards.push_back(assignees);
  }
  ASSERT_FALSE(awards.empty()) << "task 1 was never awarded";
  int fastest = 1 << 30;
  int slowest = 0;
  for (int n = 1; n <= kTeamSize; ++n) {
    ASSERT_TRUE(views[n].contains(1)) << "robot " << n << " never saw task 1";
    const TaskView& view = views[n][1];
    EXPECT_TRUE(view.bid) << "robot " << n << " did not bid for task 1";
    std::vector<std::vector<int>> seen;
    for (const auto& [cycle, assignees] : view.awards) {
      EXPECT_EQ(assignees.size(), 1U) << "robot " << n << " at " << cycle;
      seen.push_back(assignees);
    }
    EXPECT_EQ(seen, awards) << "robot " << n << " saw other awards than robot 1";
    ASSERT_FALSE(view.awards.empty()) << "robot " << n;
    ASSERT_TRUE(view.queued);
    const int latency = view.awards.front().first - *view.queued;
    fastest = std::min(fastest, latency);
    slowest = std::max(slowest, latency);
    EXPECT_EQ(view.state, "completed") << "robot " << n;
    EXPECT_EQ(view.reason, "completed by " + std::to_string(awards.back().front()))
        << "robot " << n;
  }
  std::cout << "task 1: awarded " << fastest << ".." << slowest
            << " cycles after it arrived, holders";
  for (const auto& assignees : awards) {
    std::cout << ' ' << assignees.front();
  }
  std::cout << ", completed by the last\n";

  // Task 2: its one holder was killed; every survivor noticed and awarded it
  // to the same single other robot, which keeps it underway.
  ASSERT_TRUE(second_injected) << "task 1 was not completed on every robot";
  ASSERT_TRUE(victim) << "the robots never agreed on task 2's holder";
  std::optional<int> heir;
  int noticed_first = 1 << 30;
  int noticed_last = 0;
  int reawarded_last = 0;
  bool completed = false;
  for (int n = 1; n <= kTeamSize; ++n) {
    if (n == *victim) {
      continue;
    }
    const TaskView& view = views[n][2];
    ASSERT_TRUE(view.silent_noticed) << "robot " << n << " did not notice robot " << *victim
                                     << " (killed near cycle " << kill_cycle << ") fall silent";
    noticed_first = std::min(noticed_first, *view.silent_noticed);
    noticed_last = std::max(noticed_last, *view.silent_noticed);
    const auto& [cycle, assignees] = view.awards.back();
    ASSERT_EQ(assignees.size(), 1U) << "robot " << n;
    ASSERT_GT(cycle, *view.silent_noticed) << "robot " << n << " has no award after the kill";
    if (!heir) {
      heir = assignees.front();
    }
    EXPECT_EQ(assignees.front(), *heir) << "robot " << n;
    EXPECT_NE(*heir, *victim);
    if (view.state == "completed") {
      EXPECT_EQ(view.reason, "completed by " + std::to_string(*heir)) << "robot " << n;
      completed = true;
    } else {
      EXPECT_EQ(view.state, "underway") << "robot " << n << ": " << view.reason;
    }
    reawarded_last = std::max(reawarded_last, cycle);
  }
  std::cout << "task 2: awarded to robot " << *victim << " at cycle "
            << views[*victim][2].awards.front().first << ", killed near cycle " << kill_cycle
            << ", silence noticed at " << noticed_first << ".." << noticed_last
            << ", re-awarded to robot " << *heir << " by cycle " << reawarded_last << ", "
            << (completed ? "completed by it" : "still underway") << " at the end\n";
  for (int n = 1; n <= kTeamSize; ++n) {
    if (n == *victim) {
      continue;
    }
    const Robot& robot = match.robot(n);
    EXPECT_EQ(robot.exit_status, 0) << "robot " << n;
    expect_complete_telemetry(robot, n);
  }
}

}  // namespace
}  // namespace hamr::integration
