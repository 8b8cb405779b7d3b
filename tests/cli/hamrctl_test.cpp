// hamrctl against a real hamr-manager (which runs hamr-sim and hamr-agent):
// every command on live matches, and the exit codes of the error cases.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/free_ports.hpp"

namespace hamr::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::chrono::milliseconds;
using test_support::ChildProcess;
using test_support::free_udp_base;

constexpr milliseconds kCommandTimeout{30000};
constexpr milliseconds kMatchTimeout{120000};
constexpr const char* kToken = "hamrctl-test-token";

// A loopback TCP port nobody listens on: bound, read back, released.
std::uint16_t closed_tcp_port() {
  namespace ip = boost::asio::ip;
  boost::asio::io_context io;
  ip::tcp::acceptor acceptor(io, ip::tcp::endpoint(ip::make_address("127.0.0.1"), 0));
  return acceptor.local_endpoint().port();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

class HamrctlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The manager takes HAMR_TOKEN over --token-file; the test decides.
    unsetenv("HAMR_TOKEN");
    unsetenv("HAMR_URL");
    dir_ = fs::path(::testing::TempDir()) /
           ("hamrctl-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "token") << kToken << "\n";
    const auto base = free_udp_base(3 * 2);
    ASSERT_NE(base, 0) << "no free UDP ports";
    auto manager = ChildProcess::spawn(
        {HAMR_MANAGER_PATH, "--listen", "127.0.0.1:0", "--db", (dir_ / "hamr.db").string(),
         "--token-file", (dir_ / "token").string(), "--sim", HAMR_SIM_PATH, "--agent",
         HAMR_AGENT_PATH, "--port-base", std::to_string(base), "--port-blocks", "2"});
    ASSERT_TRUE(manager) << "cannot start " << HAMR_MANAGER_PATH;
    manager_.emplace(std::move(*manager));
    const std::string prefix = "hamr-manager listening on ";
    for (;;) {
      const auto line = manager_->read_line(milliseconds(15000));
      ASSERT_TRUE(line) << "hamr-manager printed no listening line";
      if (line->rfind(prefix, 0) == 0) {
        url_ = line->substr(prefix.size());
        break;
      }
    }
    while (!url_.empty() && url_.back() == '/') {
      url_.pop_back();
    }
  }

  void TearDown() override {
    if (manager_) {
      manager_->signal(SIGTERM);
      EXPECT_TRUE(manager_->wait(milliseconds(20000)).has_value()) << "manager did not stop";
    }
    fs::remove_all(dir_);
  }

  // Runs hamrctl with --url and (unless `token` is false) --token, and
  // returns its exit status, stdout and stderr.
  Outcome hamrctl(std::vector<std::string> args, bool token = true,
                  milliseconds timeout = kCommandTimeout, std::optional<std::string> url = {}) {
    const fs::path err = dir_ / ("stderr-" + std::to_string(++runs_));
    std::vector<std::string> argv = {"/bin/sh",
                                     "-c",
                                     "err=$1; shift; exec \"$@\" 2>\"$err\"",
                                     "sh",
                                     err.string(),
                                     HAMRCTL_PATH,
                                     "--url",
                                     url.value_or(url_)};
    if (token) {
      argv.insert(argv.end(), {"--token", kToken});
    }
    argv.insert(argv.end(), args.begin(), args.end());
    Outcome outcome;
    auto child = ChildProcess::spawn(argv);
    if (!child) {
      ADD_FAILURE() << "cannot start hamrctl";
      return outcome;
    }
    outcome.out = child->read_rest(timeout);
    const auto status = child->wait(timeout);
    EXPECT_TRUE(status.has_value()) << "hamrctl did not exit: " << testing::PrintToString(args);
    outcome.status = status.value_or(-1);
    outcome.err = read_file(err);
    return outcome;
  }

  // hamrctl --json ARGS, expecting exit 0 and a JSON answer.
  json api(std::vector<std::string> args) {
    args.insert(args.begin(), "--json");
    const auto outcome = hamrctl(args);
    EXPECT_EQ(outcome.status, 0) << testing::PrintToString(args) << "\n" << outcome.err;
    auto parsed = json::parse(outcome.out, nullptr, false);
    EXPECT_FALSE(parsed.is_discarded()) << outcome.out;
    return parsed;
  }

  // Starts a synchronous match of 2 HAMR against 2 reactive robots.
  int start_match(int half_time) {
    const auto match = api({"match", "start", "--left-name", "HAMR", "--left-arch", "hamr",
                            "--right-name", "Reactive", "--right-arch", "reactive", "--players",
                            "2", "--half-time", std::to_string(half_time), "--seed", "5"});
    EXPECT_TRUE(match.contains("id")) << match.dump();
    return match.value("id", 0);
  }

  // Asks until match `id` has `status` both live (match show) and in the
  // history (match list, summary): the stream announces a final status a
  // moment before the match object shows it, and that before it is stored.
  bool wait_for_status(int id, const std::string& status) {
    const auto deadline = std::chrono::steady_clock::now() + kCommandTimeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto shown = hamrctl({"--json", "match", "show", std::to_string(id)});
      const auto listed = hamrctl({"--json", "match", "list", "--status", status});
      const auto match = json::parse(shown.out, nullptr, false);
      const auto list = json::parse(listed.out, nullptr, false);
      if (shown.status != 0 || listed.status != 0 || !match.is_object() || !list.is_object()) {
        return false;
      }
      const auto items = list.value("items", json::array());
      const bool stored = std::any_of(items.begin(), items.end(),
                                      [id](const json& item) { return item.value("id", 0) == id; });
      if (match.value("status", "") == status && stored) {
        return true;
      }
    }
    return false;
  }

  // Asks for match `id`'s robots until all `count` of them are running.
  bool wait_for_running_robots(int id, std::size_t count) {
    const auto deadline = std::chrono::steady_clock::now() + kCommandTimeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto outcome = hamrctl({"--json", "robot", "list", std::to_string(id)});
      const auto robots = json::parse(outcome.out, nullptr, false);
      if (outcome.status != 0 || !robots.is_object()) {
        return false;
      }
      const auto items = robots.value("items", json::array());
      if (items.size() == count && std::all_of(items.begin(), items.end(), [](const json& robot) {
            return robot.value("state", "") == "running";
          })) {
        return true;
      }
    }
    return false;
  }

  fs::path dir_;
  std::optional<ChildProcess> manager_;
  std::string url_;
  int runs_ = 0;
};

// Reads `watcher`'s JSON lines until `done` says so; false on timeout or end.
template <class Done>
bool read_stream_until(ChildProcess& watcher, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + kMatchTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto line = watcher.read_line(kMatchTimeout);
    if (!line) {
      return false;
    }
    const auto message = json::parse(*line, nullptr, false);
    if (message.is_object() && done(message)) {
      return true;
    }
  }
  return false;
}

TEST_F(HamrctlTest, ShortMatchRunsToTheEndAndIsSummarised) {
  const auto health = hamrctl({"health"}, false);
  EXPECT_EQ(health.status, 0) << health.err;
  EXPECT_EQ(health.out.rfind("manager ok, version 0.1.0", 0), 0U) << health.out;

  const auto none = hamrctl({"match", "list"});
  EXPECT_EQ(none.status, 0);
  EXPECT_EQ(none.out, "no matches\n");

  const int id = start_match(10);
  ASSERT_GT(id, 0);

  // Without --frames the watch ends by itself when the match is final (a
  // match over before the watch began is replayed, at --speed).
  const auto watched =
      hamrctl({"watch", std::to_string(id), "--plain", "--speed", "100"}, false, kMatchTimeout);
  EXPECT_EQ(watched.status, 0) << watched.err;
  EXPECT_NE(watched.out.find("match " + std::to_string(id) + "  finished  HAMR"), std::string::npos)
      << watched.out;

  ASSERT_TRUE(wait_for_status(id, "finished"));
  // Issue 13: watching it again replays its stored game log to the end.
  const auto replayed = hamrctl({"watch", std::to_string(id), "--plain", "--speed", "100"});
  EXPECT_EQ(replayed.status, 0) << replayed.err;
  EXPECT_NE(replayed.out.find("cycle 200 (0:20)"), std::string::npos) << replayed.out;
  EXPECT_EQ(replayed.out.find("no field frame yet"), std::string::npos) << replayed.out;
  // Its coordination lines come from the stored history: the robots started
  // at cycle 0, then exited when the match ended.
  EXPECT_NE(replayed.out.find("    0 left-1   robot  started, pid "), std::string::npos)
      << replayed.out;
  EXPECT_NE(replayed.out.find("robot  exited with code 0"), std::string::npos) << replayed.out;
  // Seek by cycle; a kill the match does not have is said (exit 3).
  const auto later = hamrctl({"watch", std::to_string(id), "--plain", "--from", "150",
                              "--frames", "1"});
  EXPECT_EQ(later.status, 0) << later.err;
  EXPECT_NE(later.out.find("cycle 150 (0:15)"), std::string::npos) << later.out;
  const auto no_kill = hamrctl({"watch", std::to_string(id), "--from-event", "kill"});
  EXPECT_EQ(no_kill.status, 3) << no_kill.out;
  EXPECT_EQ(no_kill.err, "error: match " + std::to_string(id) + " has 0 kills: there is no kill 1\n");
  const auto shown = hamrctl({"match", "show", std::to_string(id)});
  EXPECT_EQ(shown.status, 0) << shown.err;
  EXPECT_NE(shown.out.find("finished"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("cycle    200 (0:20)"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("server   embedded, synchronous, half time 10 s, seed 5"),
            std::string::npos)
      << shown.out;

  const auto listed = hamrctl({"match", "list", "--status", "finished"});
  EXPECT_EQ(listed.status, 0) << listed.err;
  EXPECT_NE(listed.out.find("ID  STATUS    LEFT         SCORE  RIGHT"), std::string::npos)
      << listed.out;
  EXPECT_EQ(hamrctl({"match", "list", "--status", "running"}).out, "no matches\n");

  const auto summary = hamrctl({"summary", std::to_string(id)});
  EXPECT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find(std::to_string(id) + "  finished"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("cycles     200 (0:20)"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("no robot was killed"), std::string::npos) << summary.out;

  for (const char* kind : {"match_started", "match_finished"}) {
    const auto events = api({"history", std::to_string(id), "events", "--kind", kind});
    EXPECT_EQ(events.value("total", 0), 1) << kind << ": " << events.dump();
  }

  const auto csv = hamrctl({"history", std::to_string(id), "events", "--csv", "--limit", "3"});
  EXPECT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("cycle,", 0), 0U) << csv.out;

  const auto messages = hamrctl({"history", std::to_string(id), "messages", "--robot", "left-1",
                                 "--direction", "sent", "--limit", "5"});
  EXPECT_EQ(messages.status, 0) << messages.err;
  EXPECT_TRUE(messages.out.rfind("CYCLE  ROBOT", 0) == 0 || messages.out == "no messages\n")
      << messages.out;

  // Issue 13: the game log as stored, also gzip-compressed; the whole
  // history list in one export; --url without its scheme; then the match
  // deleted with its folder.
  const auto match = std::to_string(id);
  const auto folder = dir_ / "hamr-data" / "matches" / match;
  fs::path stored;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".rcg" && entry.path().stem() != "incomplete") {
      stored = entry.path();
    }
  }
  ASSERT_FALSE(stored.empty()) << "no RCG in " << folder;
  const auto saved = hamrctl({"match", "log", match, "-o", (dir_ / "game.rcg").string()});
  EXPECT_EQ(saved.status, 0) << saved.err;
  EXPECT_NE(saved.out.find("saved match " + match + "'s log.rcg to "), std::string::npos)
      << saved.out;
  EXPECT_EQ(read_file(dir_ / "game.rcg"), read_file(stored));
  const auto gzip = hamrctl({"match", "log", match, "-o", (dir_ / "game.rcg.gz").string()});
  EXPECT_EQ(gzip.status, 0) << gzip.err;
  EXPECT_EQ(read_file(dir_ / "game.rcg.gz").substr(0, 2), "\x1f\x8b") << "gzip magic";
  EXPECT_LT(fs::file_size(dir_ / "game.rcg.gz"), fs::file_size(stored) / 4);

  const auto heard_total =
      api({"history", match, "messages", "--limit", "1"}).value("total", std::int64_t{-1});
  const auto exported = hamrctl(
      {"history", "export", match, "--what", "messages", "-o", (dir_ / "messages.csv").string()});
  EXPECT_EQ(exported.status, 0) << exported.err;
  const auto csv_text = read_file(dir_ / "messages.csv");
  EXPECT_EQ(static_cast<std::int64_t>(std::count(csv_text.begin(), csv_text.end(), '\n')) - 1,
            heard_total);

  const auto bare = hamrctl({"match", "show", match}, true, kCommandTimeout,
                            url_.substr(std::string("http://").size()));
  EXPECT_EQ(bare.status, 0) << bare.err;

  const auto deleted = hamrctl({"match", "delete", match});
  EXPECT_EQ(deleted.status, 0) << deleted.err;
  EXPECT_EQ(deleted.out, "match " + match + " deleted\n");
  EXPECT_EQ(hamrctl({"match", "show", match}).status, 3);
  EXPECT_FALSE(fs::exists(folder));
}

TEST_F(HamrctlTest, LiveMatchRobotsTasksAndStop) {
  // Long enough that the match is still running when the test stops it.
  const int id = start_match(3000);
  ASSERT_GT(id, 0);
  const std::string match = std::to_string(id);

  // A live feed of the match: its JSON lines tell when things happened.
  auto watcher = ChildProcess::spawn({HAMRCTL_PATH, "--url", url_, "--json", "watch", match});
  ASSERT_TRUE(watcher);
  ASSERT_TRUE(wait_for_running_robots(id, 4));

  const auto frames = hamrctl({"watch", match, "--frames", "5", "--plain"});
  EXPECT_EQ(frames.status, 0) << frames.err;
  EXPECT_EQ(frames.out.rfind("match " + match + "  ", 0), 0U) << frames.out;
  EXPECT_NE(frames.out.find("  HAMR 0 : 0 Reactive  "), std::string::npos) << frames.out;
  EXPECT_NE(frames.out.find(" +-------------------------------------+"), std::string::npos)
      << frames.out;
  EXPECT_NE(frames.out.find("HAMR left: 1-11, G goalie   Reactive right: a-k, g goalie"),
            std::string::npos);

  const auto robots = hamrctl({"robot", "list", match});
  EXPECT_EQ(robots.status, 0) << robots.err;
  for (const char* robot : {"left-1 ", "left-2 ", "right-1", "right-2"}) {
    EXPECT_NE(robots.out.find(robot), std::string::npos) << robots.out;
  }
  EXPECT_NE(robots.out.find("running"), std::string::npos) << robots.out;
  // Where the frames show the robots (x, y in metres), beside their stamina.
  EXPECT_NE(robots.out.find("POSITION  STAMINA"), std::string::npos) << robots.out;
  EXPECT_TRUE(std::regex_search(robots.out, std::regex(R"(  -?\d+\.\d, -?\d+\.\d  )")))
      << robots.out;

  const auto killed = hamrctl({"robot", "kill", match, "left-2"});
  EXPECT_EQ(killed.status, 0) << killed.err;
  EXPECT_EQ(killed.out.rfind("left-2: kill requested", 0), 0U) << killed.out;
  EXPECT_TRUE(read_stream_until(*watcher, [](const json& m) {
    return m.value("type", "") == "process" && m.value("robot", "") == "left-2" &&
           m.value("state", "") == "killed";
  })) << "no process message for the killed robot";
  const auto after = api({"robot", "list", match});
  bool killed_by_request = false;
  for (const auto& robot : after.value("items", json::array())) {
    if (robot.value("id", "") == "left-2") {
      killed_by_request = robot.value("killed_by_request", false);
    }
  }
  EXPECT_TRUE(killed_by_request) << after.dump();

  // To the goalie alone: a goalie bids on no task but defend_goal, so the
  // task stays open (bidding) until the cancel below, however fast the
  // match runs meanwhile (a field player completed it first on a loaded
  // machine).
  const auto injected = hamrctl({"task", "inject", match, "--robot", "right-1", "--kind", "mark",
                                 "--unum", "1", "--priority", "2"});
  EXPECT_EQ(injected.status, 0) << injected.err;
  EXPECT_EQ(injected.out.rfind("task ", 0), 0U) << injected.out;
  EXPECT_NE(injected.out.find("mark unum=1 for right"), std::string::npos) << injected.out;
  const auto listed = api({"task", "list", match, "--side", "right"});
  ASSERT_EQ(listed.value("total", 0), 1) << listed.dump();
  const std::string task_id = std::to_string(listed["items"][0].value("id", 0));
  const auto tasks = hamrctl({"task", "list", match, "--side", "right"});
  EXPECT_EQ(tasks.status, 0) << tasks.err;
  EXPECT_NE(tasks.out.find("mark unum=1"), std::string::npos) << tasks.out;
  EXPECT_EQ(hamrctl({"task", "list", match, "--side", "left"}).out, "no tasks\n");
  const auto task = hamrctl({"task", "show", match, task_id});
  EXPECT_EQ(task.status, 0) << task.err;
  EXPECT_NE(task.out.find("what        mark unum=1"), std::string::npos) << task.out;
  const auto cancelled = hamrctl({"task", "cancel", match, task_id});
  EXPECT_EQ(cancelled.status, 0) << cancelled.err;
  EXPECT_EQ(cancelled.out.rfind("task " + task_id + ": cancel sent", 0), 0U) << cancelled.out;
  EXPECT_EQ(hamrctl({"task", "show", match, "98"}).status, 3);

  const auto log = hamrctl({"robot", "log", match, "right-1", "--tail", "5"});
  EXPECT_EQ(log.status, 0) << log.err;

  const auto stop = hamrctl({"match", "stop", match});
  EXPECT_EQ(stop.status, 0) << stop.err;
  EXPECT_EQ(stop.out.rfind("match " + match + ": stop requested", 0), 0U) << stop.out;
  // The watcher ends by itself once the match is final.
  EXPECT_TRUE(read_stream_until(*watcher, [](const json& m) {
    return m.value("type", "") == "status" && m.value("status", "") == "stopped";
  }));
  EXPECT_EQ(watcher->wait(kCommandTimeout), 0);
  ASSERT_TRUE(wait_for_status(id, "stopped"));

  EXPECT_EQ(hamrctl({"robot", "kill", match, "left-1"}).status, 4) << "a stopped match refuses";
  const auto summary = hamrctl({"summary", match});
  EXPECT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("left-2"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("injected 1"), std::string::npos) << summary.out;
}

TEST_F(HamrctlTest, ErrorsHaveTheirExitCodes) {
  const auto unknown = hamrctl({"match", "show", "999"});
  EXPECT_EQ(unknown.status, 3);
  EXPECT_EQ(unknown.err.rfind("error: match.not_found: ", 0), 0U) << unknown.err;
  EXPECT_EQ(hamrctl({"summary", "999"}).status, 3);
  EXPECT_EQ(hamrctl({"watch", "999", "--plain"}).status, 3);

  const auto no_token = hamrctl({"match", "start"}, false);
  EXPECT_EQ(no_token.status, 5);
  EXPECT_EQ(no_token.err.rfind("error: auth.required: ", 0), 0U) << no_token.err;
  const auto wrong = hamrctl({"--token", "wrong", "match", "stop", "1"}, false);
  EXPECT_EQ(wrong.status, 5);
  EXPECT_EQ(wrong.err.rfind("error: auth.invalid: ", 0), 0U) << wrong.err;
  const auto from_file =
      hamrctl({"--token-file", (dir_ / "token").string(), "match", "stop", "999"}, false);
  EXPECT_EQ(from_file.status, 3) << from_file.err;

  const auto invalid = hamrctl({"match", "start", "--left-name", "HAMR", "--right-name", "HAMR"});
  EXPECT_EQ(invalid.status, 4);
  EXPECT_EQ(invalid.err.rfind("error: request.invalid: ", 0), 0U) << invalid.err;

  const auto usage = hamrctl({"robot", "kill", "1", "nobody"});
  EXPECT_EQ(usage.status, 2);

  const auto offline = hamrctl({"health"}, false, kCommandTimeout,
                               "http://127.0.0.1:" + std::to_string(closed_tcp_port()));
  EXPECT_EQ(offline.status, 6);
  EXPECT_EQ(offline.err.rfind("error: cannot connect to 127.0.0.1:", 0), 0U) << offline.err;
}

// Issue 11: an experiment of the ready-made `aa` plan (two short 11-v-11
// HAMR games, two at a time) followed to its end, then listed, shown and
// reported in every format; a stop once it is over and an unknown plan are
// refused.
TEST_F(HamrctlTest, ExperimentRunWaitsForItsGamesThenReports) {
  const auto run = hamrctl({"experiment", "run", "--plan", "aa", "--games", "2", "--half-time",
                            "3", "--parallel", "2", "--seed", "7", "--wait"},
                           true, kMatchTimeout);
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_EQ(run.out.rfind("experiment 1 aa running: 2 games in 1 arm, 2 at a time, seed 7\n", 0),
            0U)
      << run.out;
  EXPECT_NE(run.out.find("experiment 1: [####################] 2 of 2 games done, 0 running, 0 "
                         "pending, ETA 0s\n"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("experiment 1 aa finished (2 of 2 games done"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\nhamr-vs-hamr  2 "), std::string::npos) << run.out;

  EXPECT_NE(hamrctl({"experiment", "list"}).out.find(" 1  aa    finished   2/2  "),
            std::string::npos);
  const auto shown = hamrctl({"experiment", "show", "1"});
  EXPECT_EQ(shown.status, 0) << shown.err;
  EXPECT_NE(shown.out.find("progress    2 of 2 games done, 0 running, 0 pending"),
            std::string::npos)
      << shown.out;

  const auto csv = hamrctl({"experiment", "report", "1", "--format", "csv"});
  EXPECT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("experiment,arm,arm_name,game,seed,studied_side,state,match,", 0), 0U)
      << csv.out;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 3) << csv.out;
  const auto report = api({"experiment", "report", "1", "--format", "json"});
  ASSERT_TRUE(report.contains("arms")) << report.dump();
  EXPECT_EQ(report["arms"][0]["n"], 2);
  EXPECT_NE(hamrctl({"experiment", "report", "1"}).out.find("T.: no arm reproduces"),
            std::string::npos);

  const auto stop = hamrctl({"experiment", "stop", "1"});
  EXPECT_EQ(stop.status, 4);
  EXPECT_EQ(stop.err.rfind("error: experiment.not_running: ", 0), 0U) << stop.err;
  const auto unknown = hamrctl({"experiment", "run", "--plan", "nope"});
  EXPECT_EQ(unknown.status, 4);
  EXPECT_NE(unknown.err.find("unknown plan"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace hamr::cli
