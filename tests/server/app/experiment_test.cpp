// Experiments end to end (issue 11): a real hamr-manager playing small
// experiments of 3-v-3 synchronous hamr-sim matches with short halves;
// created, run two at a time with progress on the stream, reported; resumed
// after the manager is SIGKILLed; stopped; bad plans refused.
#include <gtest/gtest.h>
#include <signal.h>

#include <SQLiteCpp/Database.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/server/app/manager_process.hpp"
#include "tests/support/http/websocket_client.hpp"

namespace hamr::server::app {
namespace {

using namespace test;

// A plan of `arms` arms of small games (3 v 3, `half_time` seconds).
json small_plan(const std::vector<int>& arms, int half_time, int parallel) {
  json list = json::array();
  for (std::size_t a = 0; a < arms.size(); ++a) {
    list.push_back({{"name", "arm-" + std::to_string(a)},
                    {"games", arms[a]},
                    {"server", {{"half_time", half_time}}},
                    {"left", {{"name", "HAMR"}, {"players", 3}}},
                    {"right", {{"name", "Reactive"}, {"architecture", "reactive"},
                               {"players", 3}}}});
  }
  return {{"plan",
           {{"name", "small"}, {"studied", "HAMR"}, {"seed", 7}, {"parallel", parallel},
            {"arms", list}}}};
}

std::string experiment_target(const json& experiment, const std::string& tail = "") {
  return "/api/v1/experiments/" + std::to_string(experiment.value("id", 0)) + tail;
}

bool over(const json& experiment) {
  const std::string status = experiment.value("status", "");
  return status == "finished" || status == "stopped" || status == "failed";
}

// The fields of one CSV record (RFC 4180: a quoted field may hold commas and
// doubled quotes), without its line end.
std::size_t csv_field_count(const std::string& line) {
  std::size_t fields = 1;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      ++fields;
    }
  }
  return fields;
}

const json& game_of(const json& experiment, int arm, int game) {
  for (const auto& row : experiment["games"]) {
    if (row.value("arm", -1) == arm && row.value("game", -1) == game) {
      return row;
    }
  }
  static const json none;
  return none;
}

TEST(ExperimentTest, RunsTwoGamesAtATimeWithProgressAndReportsThem) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  test_http::WebSocketClient stream("127.0.0.1", manager->port());
  ASSERT_TRUE(stream.connect("/api/v1/stream"));

  auto [status, experiment] =
      manager->call("POST", "/api/v1/experiments", small_plan({2, 2}, 5, 2).dump());
  ASSERT_EQ(status, 201) << experiment.dump();
  EXPECT_EQ(experiment.value("status", ""), "running");
  EXPECT_EQ(experiment["progress"].value("games", 0), 4);
  EXPECT_EQ(experiment["games"].size(), 4U);
  EXPECT_EQ(experiment["warnings"], json::array()) << experiment.dump();

  // Progress on the stream: two games run at once, then all four finish.
  int most_running = 0;
  json last;
  std::set<std::int64_t> finished_on_stream;  // matches whose final status came
  while (auto text = stream.read_text(120s)) {
    const auto message = json::parse(*text);
    if (message.value("type", "") == "status" && message.value("status", "") == "finished") {
      finished_on_stream.insert(message.value("match", std::int64_t{0}));
    }
    if (message.value("type", "") != "experiment") {
      continue;
    }
    EXPECT_EQ(message.value("experiment", 0), experiment.value("id", -1));
    most_running = std::max(most_running, message["progress"].value("running", 0));
    last = message;
    if (message.value("status", "") != "running") {
      break;
    }
  }
  EXPECT_EQ(most_running, 2);
  EXPECT_EQ(last.value("status", ""), "finished") << last.dump();
  EXPECT_EQ(last["progress"].value("finished", 0), 4) << last.dump();
  stream.close();

  const auto done = manager->call("GET", experiment_target(experiment)).second;
  EXPECT_EQ(done.value("status", ""), "finished");
  EXPECT_FALSE(done["ended_at"].is_null());
  // Each game a normal match: listed, with the game's seed, the studied
  // team on its side (alternating), and its score as the game's outcome.
  const auto matches = manager->call("GET", "/api/v1/matches").second;
  EXPECT_EQ(matches.value("total", 0), 4) << matches.dump();
  std::map<int, std::vector<double>> diffs;
  int with_possession = 0;
  for (const auto& game : done["games"]) {
    ASSERT_EQ(game.value("state", ""), "finished") << game.dump();
    EXPECT_EQ(game.value("attempts", 0), 1);
    EXPECT_EQ(game.value("studied_side", ""), game.value("game", 0) % 2 == 0 ? "left" : "right");
    const auto match =
        manager->call("GET", "/api/v1/matches/" + std::to_string(game.value("match", 0))).second;
    EXPECT_EQ(match.value("status", ""), "finished");
    EXPECT_EQ(match["experiment"],
              json({{"id", experiment.value("id", 0)}, {"arm", game.value("arm", -1)},
                    {"game", game.value("game", -1)}}));
    EXPECT_EQ(match["config"]["server"].value("seed", -1), game.value("seed", -2));
    // ...on the stream and in the history like any match.
    EXPECT_TRUE(finished_on_stream.count(game.value("match", std::int64_t{0})))
        << game.dump();
    const auto finished_event =
        manager
            ->call("GET", "/api/v1/matches/" + std::to_string(game.value("match", 0)) +
                              "/events?kind=match_finished")
            .second;
    EXPECT_EQ(finished_event.value("total", 0), 1) << finished_event.dump();
    const std::string side = game.value("studied_side", "");
    const std::string other = side == "left" ? "right" : "left";
    EXPECT_EQ(match[side].value("name", ""), "HAMR") << match.dump();
    EXPECT_EQ(match[side].value("score", -1), game.value("studied_score", -2));
    EXPECT_EQ(match[other].value("score", -1), game.value("opponent_score", -2));
    EXPECT_EQ(game.value("goal_diff", -99),
              game.value("studied_score", 0) - game.value("opponent_score", 0));
    EXPECT_GE(game.value("cycles", 0), 100);
    // The match's summary in the studied team's view: HAMR talks, the
    // reactive team does not, on whichever side each played.
    ASSERT_TRUE(game["messages"].is_object()) << game.dump();
    int studied_sent = 0;
    for (const auto& [layer, counts] : game["messages"]["studied"].items()) {
      studied_sent += counts.value("sent", 0);
    }
    EXPECT_GT(studied_sent, 0) << game.dump();
    for (const auto& [layer, counts] : game["messages"]["opponent"].items()) {
      EXPECT_EQ(counts.value("sent", 0), 0) << game.dump();
    }
    EXPECT_EQ(game["tasks"].value("injected", -1), 0) << game.dump();
    EXPECT_TRUE(game["kills"].empty());
    // The reactive opponent holds no auction.
    ASSERT_TRUE(game["auction"].is_object()) << game.dump();
    EXPECT_EQ(game["auction"]["opponent"].value("bids", -1), 0) << game.dump();
    EXPECT_GE(game["auction"]["studied"].value("bids", -1), 0) << game.dump();
    // Possession: shares of the play_on cycles, from the frames (null for a
    // game of 2 x 50 cycles whose kick-offs took them all).
    if (game["possession"].is_object()) {
      ++with_possession;
      const auto& cycles = game["possession"]["cycles"];
      EXPECT_LE(cycles.value("studied", 0) + cycles.value("opponent", 0),
                game.value("cycles", 0));
      EXPECT_NEAR(
          game["possession"].value("studied", 0.0) + game["possession"].value("opponent", 0.0),
          1.0, 1e-9);
    } else {
      EXPECT_TRUE(game["possession"].is_null()) << game.dump();
    }
    diffs[game.value("arm", 0)].push_back(game.value("goal_diff", 0));
  }
  EXPECT_GT(with_possession, 0);

  const auto [report_status, report] = manager->call("GET", experiment_target(experiment, "/report"));
  ASSERT_EQ(report_status, 200) << report.dump();
  EXPECT_EQ(report.value("statistic", ""), "goal_diff");
  ASSERT_EQ(report["arms"].size(), 2U) << report.dump();
  for (int arm = 0; arm < 2; ++arm) {
    const auto& stats = report["arms"][arm];
    EXPECT_EQ(stats.value("name", ""), "arm-" + std::to_string(arm));
    EXPECT_EQ(stats.value("n", 0), 2) << stats.dump();
    const double mean = (diffs[arm][0] + diffs[arm][1]) / 2;
    ASSERT_TRUE(stats["mean"].is_number()) << stats.dump();
    EXPECT_DOUBLE_EQ(stats["mean"].get<double>(), mean);
  }
  // Every statistic is there (null with its error where two games cannot
  // define it).
  for (const auto& stats : report["arms"]) {
    for (const char* key : {"n", "mean", "sd", "se", "ci95", "bootstrap", "chi2", "shapiro_wilk"}) {
      EXPECT_TRUE(stats.contains(key)) << key << " " << stats.dump();
    }
  }
  ASSERT_EQ(report["comparisons"].size(), 1U);
  for (const char* key : {"z", "welch", "mann_whitney", "cohens_d"}) {
    EXPECT_TRUE(report["comparisons"][0].contains(key)) << key << " " << report.dump();
  }
  for (const auto& item : matches["items"]) {
    EXPECT_EQ(item["experiment"].value("id", 0), experiment.value("id", -1)) << item.dump();
  }

  auto csv = manager->text(experiment_target(experiment, "/report.csv"));
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "experiment,arm,arm_name,game,seed,studied_side,state,match,attempts,studied_score,"
            "opponent_score,goal_diff,cycles,studied_sent,studied_heard,studied_blocked,"
            "opponent_sent,opponent_heard,opponent_blocked,tasks_completed,tasks_failed,kills,"
            "reawarded_after_cycles,studied_possession,studied_bids,studied_awards,"
            "studied_reawards\r");
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    ++rows;
    EXPECT_EQ(csv_field_count(line), csv_field_count(header)) << line;
  }
  EXPECT_EQ(rows, 4);

  // The page of the same report: HTML, one histogram per arm, each arm's
  // goal differentials in the JSON report it is drawn from.
  for (const auto& stats : report["arms"]) {
    EXPECT_EQ(stats["goal_diffs"].size(), 2U) << stats.dump();
  }
  test_http::HttpClient page_client("127.0.0.1", manager->port());
  const auto page = page_client.request("GET", experiment_target(experiment, "/report.html"));
  ASSERT_TRUE(page) << page.error();
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->header("Content-Type"), "text/html; charset=utf-8");
  std::size_t svgs = 0;
  for (auto at = page->body.find("<svg"); at != std::string::npos;
       at = page->body.find("<svg", at + 1)) {
    ++svgs;
  }
  EXPECT_EQ(svgs, 2U) << page->body;
  EXPECT_EQ(page_client.request("GET", "/api/v1/experiments/999/report.html")->status, 404);

  const auto list = manager->call("GET", "/api/v1/experiments").second;
  EXPECT_EQ(list.value("total", 0), 1);
  EXPECT_FALSE(list["items"][0].contains("games"));
}

// Ends the manager with `signal` while the second of three games of
// `half_time` s halves plays (the first finished), starts a new one on the
// same database and checks the experiment went on: the finished game kept
// as it was, the interrupted one played again with its seed in a new match
// (its first match `first_match_status`), the third played once.
void restarts_mid_experiment(int signal, int exit_code, const std::string& first_match_status,
                             int half_time) {
  Scratch scratch;
  json experiment;
  json before;
  {
    auto manager = ManagerProcess::start(scratch);
    ASSERT_TRUE(manager);
    auto created =
        manager->call("POST", "/api/v1/experiments", small_plan({3}, half_time, 1).dump());
    ASSERT_EQ(created.first, 201) << created.second.dump();
    experiment = created.second;
    before = manager->wait_for(experiment_target(experiment), [&](const json& e) {
      const auto& second = game_of(e, 0, 1);
      if (second.value("state", "") != "running" || !second["match"].is_number()) {
        return false;
      }
      const auto match = manager->call("GET", "/api/v1/matches/" +
                                                  std::to_string(second.value("match", 0)))
                             .second;
      return match.value("status", "") == "running" && match.value("cycle", 0) > 20;
    });
    manager->process().signal(signal);
    EXPECT_EQ(manager->process().wait(30s), exit_code);
  }
  ASSERT_EQ(game_of(before, 0, 0).value("state", ""), "finished") << before.dump();
  const auto interrupted_match = game_of(before, 0, 1).value("match", 0);
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const auto done = manager->wait_for(experiment_target(experiment), over, 180s);
  EXPECT_EQ(done.value("status", ""), "finished") << done.dump();
  EXPECT_EQ(done["progress"].value("finished", 0), 3) << done.dump();
  EXPECT_EQ(game_of(done, 0, 0), game_of(before, 0, 0));
  const auto& replayed = game_of(done, 0, 1);
  EXPECT_EQ(replayed.value("attempts", 0), 2) << replayed.dump();
  EXPECT_NE(replayed.value("match", 0), interrupted_match);
  EXPECT_EQ(replayed.value("seed", -1), game_of(before, 0, 1).value("seed", -2));
  const auto again =
      manager->call("GET", "/api/v1/matches/" + std::to_string(replayed.value("match", 0))).second;
  EXPECT_EQ(again["config"]["server"].value("seed", -1), replayed.value("seed", -2));
  EXPECT_EQ(manager->call("GET", "/api/v1/matches/" + std::to_string(interrupted_match))
                .second.value("status", ""),
            first_match_status);
  EXPECT_EQ(game_of(done, 0, 2).value("attempts", 0), 1);
}

TEST(ExperimentTest, GoesOnAfterTheManagerIsKilledAndReplaysTheInterruptedGame) {
  restarts_mid_experiment(SIGKILL, 128 + SIGKILL, "aborted", 10);
}

// A graceful restart (SIGTERM): the shutdown stops the game's match, and the
// next manager plays the game again rather than counting it stopped. Halves
// of 60 s (1200 cycles a game): a game of 200 synchronous cycles may well
// finish, as it should, before the shutdown reaches it.
TEST(ExperimentTest, GoesOnAfterAGracefulRestartAndReplaysTheGameItStopped) {
  restarts_mid_experiment(SIGTERM, 0, "stopped", 60);
}

TEST(ExperimentTest, StopStopsTheRunningGamesAndKeepsTheRest) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  // Arm 0: one short game; arm 1: three long ones; two at a time. Stopped
  // once the short game finished and two long ones run.
  json plan = small_plan({1, 3}, 120, 2);
  plan["plan"]["arms"][0]["server"]["half_time"] = 5;
  auto [status, experiment] = manager->call("POST", "/api/v1/experiments", plan.dump());
  ASSERT_EQ(status, 201) << experiment.dump();
  manager->wait_for(experiment_target(experiment), [](const json& e) {
    return e["progress"].value("finished", 0) == 1 && e["progress"].value("running", 0) == 2;
  });
  auto [stop_status, stopped] = manager->call("POST", experiment_target(experiment, "/stop"));
  EXPECT_EQ(stop_status, 202) << stopped.dump();
  EXPECT_EQ(stopped.value("status", ""), "stopped");
  const auto done = manager->wait_for(experiment_target(experiment), [](const json& e) {
    return e["progress"].value("running", 1) == 0;
  });
  EXPECT_EQ(done.value("status", ""), "stopped");
  EXPECT_EQ(done["progress"].value("finished", 0), 1) << done.dump();
  EXPECT_EQ(done["progress"].value("stopped", 0), 2) << done.dump();
  EXPECT_EQ(done["progress"].value("pending", 0), 1) << done.dump();
  for (const auto& game : done["games"]) {
    if (game.value("state", "") == "stopped") {
      const auto match =
          manager->call("GET", "/api/v1/matches/" + std::to_string(game.value("match", 0)))
              .second;
      EXPECT_EQ(match.value("status", ""), "stopped") << match.dump();
    }
  }
  // What finished is kept: the short game, with its outcome, in the report.
  const auto& kept = game_of(done, 0, 0);
  ASSERT_EQ(kept.value("state", ""), "finished") << done.dump();
  const auto report = manager->call("GET", experiment_target(experiment, "/report")).second;
  EXPECT_EQ(report["arms"][0].value("n", 0), 1) << report.dump();
  EXPECT_EQ(report["arms"][0]["goal_diffs"], json::array({kept["goal_diff"]})) << report.dump();
  EXPECT_EQ(report["arms"][1].value("n", -1), 0) << report.dump();
  EXPECT_EQ(manager->call("GET", "/api/v1/matches?status=running").second.value("total", -1), 0);
  auto [again_status, again] = manager->call("POST", experiment_target(experiment, "/stop"));
  EXPECT_EQ(again_status, 409) << again.dump();
  EXPECT_EQ(again["error"].value("code", ""), "experiment.not_running");
  EXPECT_EQ(manager->call("GET", "/api/v1/experiments/999").first, 404);
}

// A game's end the store keeps refusing (a trigger stands in for a full disk
// or a failing statement): after its attempts the runner records the game
// failed, plays nothing more, and ends the experiment failed with the
// reason, so the record never shows a game running in an experiment that
// is over, nor an outcome it does not hold. The next manager does not play
// the failed experiment again.
TEST(ExperimentTest, AGameEndTheStoreRefusesEndsTheExperimentFailedWithTheReason) {
  Scratch scratch;
  json experiment;
  {
    auto manager = ManagerProcess::start(scratch);
    ASSERT_TRUE(manager);
    {
      SQLite::Database db((scratch.path() / "hamr.db").string(), SQLite::OPEN_READWRITE);
      db.exec(
          "CREATE TRIGGER refuse_finished_games BEFORE UPDATE OF state ON experiment_games "
          "WHEN NEW.state = 'finished' BEGIN SELECT RAISE(ABORT, 'refused by the test'); END");
    }
    auto created = manager->call("POST", "/api/v1/experiments", small_plan({2}, 5, 1).dump());
    ASSERT_EQ(created.first, 201) << created.second.dump();
    experiment = created.second;
    const auto done = manager->wait_for(experiment_target(experiment), over);
    EXPECT_EQ(done.value("status", ""), "failed") << done.dump();
    const std::string error = done.value("error", "");
    EXPECT_NE(error.find("the end of game 0 of arm arm-0"), std::string::npos) << error;
    EXPECT_NE(error.find("refused by the test"), std::string::npos) << error;
    const auto& lost = game_of(done, 0, 0);
    EXPECT_EQ(lost.value("state", ""), "failed") << done.dump();
    EXPECT_TRUE(lost["goal_diff"].is_null()) << lost.dump();
    ASSERT_TRUE(lost["match"].is_number()) << lost.dump();
    // The match itself is recorded whole; only the experiment's row of it
    // was refused.
    EXPECT_EQ(manager->call("GET", "/api/v1/matches/" + std::to_string(lost.value("match", 0)))
                  .second.value("status", ""),
              "finished");
    const auto& unplayed = game_of(done, 0, 1);
    EXPECT_EQ(unplayed.value("state", ""), "pending") << done.dump();
    EXPECT_EQ(unplayed.value("attempts", -1), 0) << done.dump();
    EXPECT_EQ(manager->call("GET", "/api/v1/matches?status=running").second.value("total", -1),
              0);
    const auto report = manager->call("GET", experiment_target(experiment, "/report")).second;
    EXPECT_EQ(report["arms"][0].value("n", -1), 0) << report.dump();
  }
  {
    SQLite::Database db((scratch.path() / "hamr.db").string(), SQLite::OPEN_READWRITE);
    db.exec("DROP TRIGGER refuse_finished_games");
  }
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const auto again = manager->call("GET", experiment_target(experiment)).second;
  EXPECT_EQ(again.value("status", ""), "failed") << again.dump();
  EXPECT_EQ(game_of(again, 0, 0).value("state", ""), "failed") << again.dump();
  EXPECT_EQ(game_of(again, 0, 1).value("state", ""), "pending") << again.dump();
  EXPECT_EQ(manager->call("GET", "/api/v1/matches?status=running").second.value("total", -1), 0);
}

// A plan bigger than any disk a test runs on (8 arms of 1000 games of
// 11 v 11 and two 3600 s halves: about 6.7 TB) is accepted, with a warning
// that says how much it writes and how much room there is.
TEST(ExperimentTest, APlanThatWouldFillTheDiskIsAcceptedWithAWarning) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  json plan = small_plan(std::vector<int>(8, 1000), 3600, 1);
  for (auto& arm : plan["plan"]["arms"]) {
    arm["left"]["players"] = 11;
    arm["right"]["players"] = 11;
  }
  auto [status, experiment] = manager->call("POST", "/api/v1/experiments", plan.dump());
  ASSERT_EQ(status, 201) << experiment.dump();
  ASSERT_EQ(experiment["warnings"].size(), 1U) << experiment.dump();
  const std::string warning = experiment["warnings"][0];
  EXPECT_NE(warning.find("the plan writes about 6.7 TB (database 3.9 TB, game logs 2.8 TB)"), std::string::npos) << warning;
  EXPECT_NE(warning.find(scratch.path().string()), std::string::npos) << warning;
  EXPECT_NE(warning.find("free: it may fill before the plan ends"), std::string::npos) << warning;
  EXPECT_EQ(manager->call("POST", experiment_target(experiment, "/stop")).first, 202);
  // The warning belongs to the answer of the create, not to the record.
  EXPECT_FALSE(manager->call("GET", experiment_target(experiment)).second.contains("warnings"));
}

TEST(ExperimentTest, BadPlansAreRefusedWithEveryFieldError) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [status, refused] = manager->call(
      "POST", "/api/v1/experiments", R"({"plan":"nope","games":0,"parallel":0})");
  EXPECT_EQ(status, 400) << refused.dump();
  EXPECT_EQ(refused["error"].value("code", ""), "request.invalid");
  std::vector<std::string> fields;
  for (const auto& detail : refused["error"]["details"]) {
    fields.push_back(detail.value("field", ""));
  }
  EXPECT_EQ(fields, (std::vector<std::string>{"games", "parallel", "plan"})) << refused.dump();

  json plan = small_plan({0}, 5, 1);
  plan["plan"]["arms"][0]["left"]["architecture"] = "telepathy";
  auto [bad_status, bad] = manager->call("POST", "/api/v1/experiments", plan.dump());
  EXPECT_EQ(bad_status, 400) << bad.dump();
  std::vector<std::string> arm_fields;
  for (const auto& detail : bad["error"]["details"]) {
    arm_fields.push_back(detail.value("field", ""));
  }
  EXPECT_EQ(arm_fields, (std::vector<std::string>{"plan.arms[0].games",
                                                  "plan.arms[0].left.architecture"}))
      << bad.dump();
  // Nothing was created.
  EXPECT_EQ(manager->call("GET", "/api/v1/experiments").second.value("total", -1), 0);
  EXPECT_EQ(manager->call("GET", "/api/v1/matches").second.value("total", -1), 0);
}

// Faults (the robustness plan's): a task injected into the studied team,
// then one of its robots killed, at the arm's cycles, on either side.
TEST(ExperimentTest, FaultsInjectATaskAndKillTheStudiedTeamsRobots) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  json plan = small_plan({2}, 5, 2);
  plan["plan"]["arms"][0]["faults"] = {
      {"task", {{"cycle", 20}, {"kind", "goto"}, {"params", {{"x", 10}, {"y", 10}}}}},
      {"kill", {{"cycle", 40}, {"count", 1}}}};
  auto [status, experiment] = manager->call("POST", "/api/v1/experiments", plan.dump());
  ASSERT_EQ(status, 201) << experiment.dump();
  EXPECT_EQ(experiment["plan"]["arms"][0]["faults"]["kill"].value("count", 0), 1);
  const auto done = manager->wait_for(experiment_target(experiment), over);
  ASSERT_EQ(done.value("status", ""), "finished") << done.dump();
  for (const auto& game : done["games"]) {
    ASSERT_EQ(game.value("state", ""), "finished") << game.dump();
    EXPECT_EQ(game["tasks"].value("injected", 0), 1) << game.dump();
    ASSERT_EQ(game["kills"].size(), 1U) << game.dump();
    const std::string robot = game["kills"][0].value("robot", "");
    EXPECT_EQ(robot.substr(0, robot.find('-')), game.value("studied_side", "")) << robot;
    // The synchronous game waits at a fault's cycle until it is applied.
    EXPECT_EQ(game["kills"][0].value("cycle", 0), 40) << game.dump();
    const auto match = std::to_string(game.value("match", 0));
    const auto tasks = manager->call("GET", "/api/v1/matches/" + match + "/tasks").second;
    ASSERT_EQ(tasks.value("total", 0), 1) << tasks.dump();
    EXPECT_EQ(tasks["items"][0].value("side", ""), game.value("studied_side", ""));
    EXPECT_EQ(tasks["items"][0].value("created_cycle", 0), 20) << tasks.dump();
    // The injected task was bid for by the studied team's robots.
    EXPECT_GT(game["auction"]["studied"].value("bids", 0), 0) << game.dump();
  }
  const auto report = manager->call("GET", experiment_target(experiment, "/report")).second;
  const auto& outcomes = report["arms"][0]["outcomes"];
  EXPECT_EQ(outcomes.value("tasks_injected", 0), 2) << report.dump();
  EXPECT_EQ(outcomes["reawarded_after_cycles"].size() + outcomes.value("kills_not_reawarded", 0),
            2U)
      << outcomes.dump();
  EXPECT_GT(outcomes["studied_messages_per_game"].value("sent", 0.0), 0.0) << outcomes.dump();
  // The per-k summary: the one killing arm, its two games, k = 1.
  ASSERT_EQ(report["by_kills"].size(), 1U) << report.dump();
  EXPECT_EQ(report["by_kills"][0].value("k", -1), 1);
  EXPECT_EQ(report["by_kills"][0].value("n", 0), 2);
  EXPECT_EQ(report["by_kills"][0]["task_completion"], outcomes["task_completion"]);
  // The CSV of a game with kills (a JSON list of delays in a field) parses
  // to the header's fields, one kill a row.
  std::istringstream csv(manager->text(experiment_target(experiment, "/report.csv")));
  std::string header;
  std::getline(csv, header);
  int rows = 0;
  for (std::string line; std::getline(csv, line); ++rows) {
    EXPECT_EQ(csv_field_count(line), csv_field_count(header)) << line;
  }
  EXPECT_EQ(rows, 2);
}

TEST(ExperimentTest, TheSamePlanWithFaultsPlaysTheSameGameTwice) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  // One game, a task at cycle 30 and a kill at cycle 60, played by two
  // experiments of the same plan one after the other.
  json plan = small_plan({1}, 5, 1);
  plan["plan"]["arms"][0]["faults"] = {
      {"task", {{"cycle", 30}, {"kind", "goto"}, {"params", {{"x", -10}, {"y", 5}}}}},
      {"kill", {{"cycle", 60}, {"count", 1}}}};
  std::vector<json> games;
  std::vector<json> tasks;
  for (int run = 0; run < 2; ++run) {
    auto [status, experiment] = manager->call("POST", "/api/v1/experiments", plan.dump());
    ASSERT_EQ(status, 201) << experiment.dump();
    const auto done = manager->wait_for(experiment_target(experiment), over);
    ASSERT_EQ(done.value("status", ""), "finished") << done.dump();
    ASSERT_EQ(done["games"].size(), 1U) << done.dump();
    const json& game = done["games"][0];
    ASSERT_EQ(game.value("state", ""), "finished") << game.dump();
    const auto match = std::to_string(game.value("match", 0));
    const auto list = manager->call("GET", "/api/v1/matches/" + match + "/tasks").second;
    ASSERT_EQ(list.value("total", 0), 1) << list.dump();
    games.push_back(game);
    tasks.push_back(list["items"][0]);
  }
  for (int run = 0; run < 2; ++run) {
    EXPECT_EQ(tasks[run].value("created_cycle", 0), 30) << tasks[run].dump();
    ASSERT_EQ(games[run]["kills"].size(), 1U) << games[run].dump();
    EXPECT_EQ(games[run]["kills"][0].value("cycle", 0), 60) << games[run].dump();
  }
  EXPECT_EQ(games[0].value("seed", 0), games[1].value("seed", 0));
  EXPECT_EQ(games[0]["kills"][0].value("robot", ""), games[1]["kills"][0].value("robot", ""));
  // The same game both times, as its record tells it (issue 14): the
  // messages, bids and awards come from the robots' telemetry, all of it.
  for (const char* field : {"studied_score", "opponent_score", "cycles", "messages", "auction",
                            "tasks", "kills"}) {
    EXPECT_EQ(games[0][field], games[1][field]) << field;
  }
}

}  // namespace
}  // namespace hamr::server::app
