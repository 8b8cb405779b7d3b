// Whole matches: hamr-sim in synchronous auto mode and two hamr-test-team
// processes play a short match to time_over over loopback UDP.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/child_process.hpp"

namespace hamr::integration {
namespace {

using std::chrono::milliseconds;
using test_support::ChildProcess;
namespace fs = std::filesystem;

constexpr int kHalfTimeSeconds = 30;  // 300 cycles a half
constexpr int kMatchCycles = 2 * kHalfTimeSeconds * 10;
constexpr milliseconds kMatchTimeout{120000};

struct MatchRun {
  int sim_status = -1;
  int left_status = -1;
  int right_status = -1;
  std::string sim_stdout;
  nlohmann::json result;  // the result file
  std::string rcg;        // the game log's text
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

MatchRun play_match(const fs::path& dir, int seed, bool synchronous = true,
                    std::vector<std::string> extra = {}) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  MatchRun run;
  std::vector<std::string> args = {
      HAMR_SIM_PATH, std::string("server::synch_mode=") + (synchronous ? "true" : "false"),
      "server::auto_mode=true", "server::port=0", "server::coach_port=0",
      "server::olcoach_port=0", "server::half_time=" + std::to_string(kHalfTimeSeconds),
      "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
      "server::kick_off_wait=10", "server::game_over_wait=1",
      "server::game_log_dir=" + dir.string(), "server::text_log_dir=" + dir.string(),
      "server::game_log_dated=false", "server::text_log_dated=false",
      // Generous: a missed (done) would make the match depend on the
      // machine's load.
      "server::synch_timeout_ms=5000", "hamr::seed=" + std::to_string(seed)};
  args.insert(args.end(), extra.begin(), extra.end());
  auto sim = ChildProcess::spawn(args);
  if (!sim) {
    ADD_FAILURE() << "cannot start " << HAMR_SIM_PATH;
    return run;
  }
  const auto banner = sim->read_line(milliseconds(10000));
  if (!banner) {
    ADD_FAILURE() << "hamr-sim printed nothing";
    return run;
  }
  run.sim_stdout = *banner + "\n";
  const auto at = banner->find("players on port ");
  if (at == std::string::npos) {
    ADD_FAILURE() << "unexpected banner: " << *banner;
    return run;
  }
  const std::string port = std::to_string(std::stoi(banner->substr(at + 16)));

  // The first team to connect plays left: start the second only once all
  // of the first are in, so sides do not depend on a race.
  auto left = ChildProcess::spawn({HAMR_TEST_TEAM_PATH, "Alpha", port});
  while (auto line = sim->read_line(milliseconds(10000))) {
    run.sim_stdout += *line + "\n";
    if (line->find("(Alpha 11) connected") != std::string::npos) {
      break;
    }
  }
  auto right = ChildProcess::spawn({HAMR_TEST_TEAM_PATH, "Beta", port});
  if (!left || !right) {
    ADD_FAILURE() << "cannot start " << HAMR_TEST_TEAM_PATH;
    return run;
  }
  run.sim_status = sim->wait(kMatchTimeout).value_or(-1);
  run.sim_stdout += sim->read_rest(milliseconds(100));
  run.left_status = left->wait(milliseconds(10000)).value_or(-1);
  run.right_status = right->wait(milliseconds(10000)).value_or(-1);

  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") {
      run.result = nlohmann::json::parse(read_file(entry.path()), nullptr, false);
    }
  }
  if (run.result.is_object() && run.result.contains("game_log")) {
    run.rcg = read_file(run.result["game_log"].get<std::string>());
  }
  return run;
}

// The RCG without the result message, which carries the wall-clock minute.
std::string without_result_line(const std::string& rcg) {
  std::string out;
  for (const auto& line : lines_of(rcg)) {
    if (line.find("(result ") == std::string::npos) {
      out += line + "\n";
    }
  }
  return out;
}

fs::path test_dir(const std::string& name) {
  return fs::temp_directory_path() /
         ("hamr-match-test-" + std::to_string(::getpid()) + "-" + name);
}

// One match, every property of its outputs: processes, result, goals, log.
TEST(MatchTest, ShortMatchPlaysToTimeOverWithResultAndCompleteGameLog) {
  const auto dir = test_dir("one");
  const MatchRun run = play_match(dir, 7);
  EXPECT_EQ(run.sim_status, 0) << run.sim_stdout;
  EXPECT_EQ(run.left_status, 0);
  EXPECT_EQ(run.right_status, 0);

  const auto& result = run.result;
  ASSERT_TRUE(result.is_object()) << run.sim_stdout;
  EXPECT_EQ(result["left"]["name"], "Alpha");
  EXPECT_EQ(result["right"]["name"], "Beta");
  EXPECT_EQ(result["cycles"], kMatchCycles);
  EXPECT_EQ(result["seed"], 7);
  const int left = result["left"]["score"];
  const int right = result["right"]["score"];
  EXPECT_GT(left + right, 0) << "no goal in " << kMatchCycles << " cycles";
  EXPECT_NE(run.sim_stdout.find("\tScore: " + std::to_string(left) + " - " +
                                std::to_string(right) + "\n"),
            std::string::npos)
      << run.sim_stdout;
  // The same JSON is the last line on stdout.
  const auto stdout_lines = lines_of(run.sim_stdout);
  ASSERT_FALSE(stdout_lines.empty());
  EXPECT_EQ(nlohmann::json::parse(stdout_lines.back(), nullptr, false), result);
  EXPECT_GT(result["left"]["says"].get<int>(), 0);
  EXPECT_GT(result["right"]["says"].get<int>(), 0);

  const auto lines = lines_of(run.rcg);
  ASSERT_GT(lines.size(), 21U);
  EXPECT_EQ(lines[0], "ULG6");
  EXPECT_TRUE(lines[1].starts_with("(server_param ")) << lines[1];
  EXPECT_TRUE(lines[2].starts_with("(player_param ")) << lines[2];
  for (int id = 0; id < 18; ++id) {
    EXPECT_TRUE(lines[static_cast<std::size_t>(3 + id)].starts_with(
        "(player_type (id " + std::to_string(id) + ")"));
  }
  std::set<int> show_times;
  int time_over_modes = 0;
  for (const auto& line : lines) {
    if (line.starts_with("(show ")) {
      show_times.insert(std::stoi(line.substr(6)));
    }
    if (line.starts_with("(playmode ") && line.ends_with(" time_over)")) {
      ++time_over_modes;
    }
  }
  // A show for every cycle 1…600; only the half-time cycle, spent in
  // before_kick_off (never logged), may have none.
  std::vector<int> missing;
  for (int time = 1; time <= kMatchCycles; ++time) {
    if (!show_times.contains(time) && time != kMatchCycles / 2) {
      missing.push_back(time);
    }
  }
  EXPECT_TRUE(missing.empty()) << missing.size() << " cycles without a show, first "
                               << (missing.empty() ? 0 : missing.front());
  ASSERT_FALSE(show_times.empty());
  EXPECT_EQ(*show_times.begin(), 1);
  EXPECT_EQ(*show_times.rbegin(), kMatchCycles);
  EXPECT_EQ(time_over_modes, 1);
  EXPECT_NE(run.rcg.find("(msg " + std::to_string(kMatchCycles) + " 1 \"(result "),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(MatchTest, SameSeedGivesTheSameGameLog) {
  // The same folder both times: game_log_dir is part of the logged
  // server_param line.
  const auto dir = test_dir("same-seed");
  const MatchRun first = play_match(dir, 11);
  const MatchRun second = play_match(dir, 11);
  ASSERT_FALSE(first.rcg.empty()) << first.sim_stdout;
  ASSERT_FALSE(second.rcg.empty()) << second.sim_stdout;
  const auto first_lines = lines_of(without_result_line(first.rcg));
  const auto second_lines = lines_of(without_result_line(second.rcg));
  EXPECT_EQ(first_lines.size(), second_lines.size());
  for (std::size_t i = 0; i < std::min(first_lines.size(), second_lines.size()); ++i) {
    if (first_lines[i] != second_lines[i]) {
      ADD_FAILURE() << "the game logs differ from line " << i + 1 << ":\n"
                    << first_lines[i].substr(0, 400) << "\n"
                    << second_lines[i].substr(0, 400);
      break;
    }
  }
  for (const char* side : {"left", "right"}) {
    EXPECT_EQ(first.result[side], second.result[side]) << side;
  }
  EXPECT_EQ(first.result["cycles"], second.result["cycles"]);
  fs::remove_all(dir);
}

TEST(MatchTest, RealTimeMatchPlaysToTimeOverOnTheClock) {
  // 20 ms cycles and 1 s halves (later options win): 50 cycles a half.
  const auto dir = test_dir("real-time");
  const auto start = std::chrono::steady_clock::now();
  const MatchRun run = play_match(dir, 5, false,
                                  {"server::simulator_step=20", "server::half_time=1"});
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(run.sim_status, 0) << run.sim_stdout;
  EXPECT_EQ(run.left_status, 0);
  EXPECT_EQ(run.right_status, 0);
  ASSERT_TRUE(run.result.is_object()) << run.sim_stdout;
  EXPECT_EQ(run.result["cycles"], 100);
  // 100 cycles of play plus the 10 kick-off cycles cannot take less than
  // 110 × 20 ms on a real-time clock.
  EXPECT_GE(elapsed, milliseconds(110 * 20));
  fs::remove_all(dir);
}

TEST(MatchTest, SigtermEndsTheMatchWithClosedLogsAndAResult) {
  const auto dir = test_dir("sigterm");
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto sim = ChildProcess::spawn({HAMR_SIM_PATH, "server::port=0", "server::coach_port=0",
                                  "server::olcoach_port=0", "server::game_log_dated=false",
                                  "server::text_log_dated=false",
                                  "server::game_log_dir=" + dir.string(),
                                  "server::text_log_dir=" + dir.string(), "hamr::seed=3"});
  ASSERT_TRUE(sim.has_value());
  ASSERT_TRUE(sim->read_line(milliseconds(10000)).has_value());
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait(milliseconds(10000)), 0);
  const auto lines = lines_of(sim->read_rest(milliseconds(100)));
  ASSERT_FALSE(lines.empty());
  const auto result = nlohmann::json::parse(lines.back(), nullptr, false);
  ASSERT_TRUE(result.is_object()) << lines.back();
  EXPECT_EQ(result["seed"], 3);
  EXPECT_EQ(result["cycles"], 0);
  // Renamed from incomplete.rcg to the final name, the result next to it.
  const fs::path game_log = result["game_log"].get<std::string>();
  EXPECT_EQ(game_log.parent_path(), dir);
  EXPECT_TRUE(fs::exists(game_log));
  EXPECT_TRUE(fs::exists(result["text_log"].get<std::string>()));
  EXPECT_FALSE(fs::exists(dir / "incomplete.rcg"));
  EXPECT_TRUE(fs::exists(fs::path(game_log).replace_extension(".json")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hamr::integration
