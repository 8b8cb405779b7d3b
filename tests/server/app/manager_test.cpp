// Whole-manager tests: a real hamr-manager process over loopback, driving
// real small synchronous matches (hamr-sim + hamr-agent robots) through the
// REST API and the WebSocket stream, and its fault handling.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <SQLiteCpp/Database.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <thread>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/server/app/manager_process.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/http/http_client.hpp"
#include "tests/support/http/websocket_client.hpp"

namespace hamr::server::app {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

using namespace test;

std::string small_match(int half_time) {
  return json{{"server", {{"half_time", half_time}, {"seed", 7}}},
              {"left", {{"name", "HAMR"}, {"players", 3}}},
              {"right", {{"name", "Reactive"}, {"players", 3}}}}
      .dump();
}

std::string match_target(const json& match, const std::string& tail = "") {
  return "/api/v1/matches/" + std::to_string(match.value("id", 0)) + tail;
}

// Starts small_match(300) on `manager` and waits until it plays past cycle
// 10; the created match object.
json start_running_small_match(ManagerProcess& manager) {
  auto [status, match] = manager.call("POST", "/api/v1/matches", small_match(300));
  EXPECT_EQ(status, 201) << match.dump();
  manager.wait_for(match_target(match), [](const json& m) {
    return m.value("status", "") == "running" && m.value("cycle", 0) > 10;
  });
  return match;
}

TEST(ManagerTest, SmallMatchPlaysToTheEndThroughApiAndStream) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [status, match] = manager->call("POST", "/api/v1/matches", small_match(5));
  ASSERT_EQ(status, 201) << match.dump();
  EXPECT_EQ(match["config"]["server"].value("seed", 0), 7);
  EXPECT_EQ(match["left"].value("name", ""), "HAMR");

  test_http::WebSocketClient stream("127.0.0.1", manager->port());
  ASSERT_TRUE(stream.connect("/api/v1/stream?match=" + std::to_string(match.value("id", 0))));
  // A client that takes only two telemetry kinds gets those and nothing
  // else of the telemetry, and no gap (a kind left out is not lost).
  test_http::WebSocketClient narrow("127.0.0.1", manager->port());
  ASSERT_TRUE(narrow.connect("/api/v1/stream?match=" + std::to_string(match.value("id", 0)) +
                             "&telemetry=say,play"));
  int frames = 0;
  std::set<std::string> types;
  std::set<std::string> telemetry_kinds;
  json final_status;
  while (auto text = stream.read_text(60s)) {
    const auto message = json::parse(*text);
    types.insert(message.value("type", ""));
    if (message.value("type", "") == "telemetry") {
      telemetry_kinds.insert(message["event"].value("event", ""));
    }
    if (message.value("type", "") == "frame") {
      ++frames;
      EXPECT_LE(message["players"].size(), 6U);
    }
    if (message.value("type", "") == "status" && message.value("status", "") == "finished") {
      final_status = message;
      break;
    }
  }
  EXPECT_GT(frames, 0);
  EXPECT_TRUE(types.count("telemetry"));
  EXPECT_TRUE(types.count("process"));
  EXPECT_GT(telemetry_kinds.size(), 2U) << "the whole stream carries more kinds than the narrow one";
  std::set<std::string> narrow_kinds;
  std::set<std::string> narrow_types;
  while (auto text = narrow.read_text(60s)) {
    const auto message = json::parse(*text);
    narrow_types.insert(message.value("type", ""));
    if (message.value("type", "") == "telemetry") {
      narrow_kinds.insert(message["event"].value("event", ""));
    }
    if (message.value("type", "") == "status" && message.value("status", "") == "finished") {
      break;
    }
  }
  EXPECT_EQ(narrow_kinds, (std::set<std::string>{"say", "play"}));
  EXPECT_FALSE(narrow_types.count("gap"));
  EXPECT_TRUE(narrow_types.count("frame"));
  narrow.close();
  // A client reacting to the final status reads it everywhere at once.
  const auto at_once = manager->call("GET", match_target(match)).second;
  EXPECT_EQ(at_once.value("status", ""), "finished");
  const auto listed = manager->call("GET", "/api/v1/matches?status=finished").second;
  EXPECT_EQ(listed.value("total", 0), 1) << listed.dump();
  EXPECT_EQ(manager->call("GET", match_target(match, "/summary")).second.value("status", ""),
            "finished");
  stream.close();
  ASSERT_EQ(final_status.value("status", ""), "finished");
  EXPECT_GE(final_status.value("cycle", 0), 100);
  const json& ports = at_once["ports"];
  EXPECT_GT(ports.value("player", 0), 0) << at_once.dump();
  EXPECT_EQ(ports.value("trainer", 0), ports.value("player", 0) + 1);
  EXPECT_EQ(ports.value("coach", 0), ports.value("player", 0) + 2);
  EXPECT_EQ(listed["items"][0]["ports"], ports);

  const auto done = manager->wait_for(match_target(match), [](const json& m) {
    return m.value("status", "") == "finished" && !m["ended_at"].is_null();
  });
  EXPECT_EQ(done["left"].value("score", -1), final_status["score"].value("left", -2));
  const auto robots = manager->wait_for(match_target(match, "/robots"), [](const json& list) {
    for (const auto& robot : list["items"]) {
      if (robot.value("state", "") == "running" || robot.value("state", "") == "starting") {
        return false;
      }
    }
    return list["items"].size() == 6U;
  });
  for (const auto& robot : robots["items"]) {
    EXPECT_EQ(robot.value("state", ""), "exited") << robot.dump();
    EXPECT_FALSE(robot.value("killed_by_request", true));
    EXPECT_TRUE(robot["stamina"].is_number()) << robot.dump();
  }
  // The store commits in batches: the finished match's last rows follow the
  // live status by up to one batch window.
  manager->wait_for(match_target(match, "/events?kind=match_finished"),
                    [](const json& list) { return list.value("total", 0) == 1; });
  const auto events = manager->call("GET", match_target(match, "/events?limit=1000")).second;
  std::set<std::string> kinds;
  for (const auto& event : events["items"]) {
    kinds.insert(event.value("kind", ""));
  }
  for (const char* kind : {"match_started", "match_finished", "play_mode", "robot_started"}) {
    EXPECT_TRUE(kinds.count(kind)) << kind << " in " << events.dump().substr(0, 500);
  }
  for (const char* history : {"/utilities", "/bids", "/awards", "/messages", "/summary",
                              "/tasks"}) {
    EXPECT_EQ(manager->call("GET", match_target(match, history)).first, 200) << history;
  }
  EXPECT_GT(manager->call("GET", match_target(match, "/messages")).second.value("total", 0), 0);
  EXPECT_EQ(manager->text(match_target(match, "/events?format=csv")).substr(0, 5), "cycle");
  const auto summary = manager->call("GET", match_target(match, "/summary")).second;
  EXPECT_EQ(summary.value("status", ""), "finished");
  EXPECT_EQ(summary.value("cycles", 0), final_status.value("cycle", -1));
  EXPECT_EQ(summary.value("cycles", 0), done.value("cycle", -1));
  EXPECT_GT(summary["telemetry"].value("stored", 0), 0);
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 409);
  const auto health = manager->call("GET", "/api/v1/health").second;
  EXPECT_EQ(health.value("matches_running", -1), 0);

  manager->process().signal(SIGTERM);
  EXPECT_EQ(manager->process().wait(30s), 0);
}

TEST(ManagerTest, KilledRobotIsRecordedAndTheMatchGoesOn) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [status, match] = manager->call("POST", "/api/v1/matches", small_match(15));
  ASSERT_EQ(status, 201) << match.dump();
  manager->wait_for(match_target(match), [](const json& m) {
    return m.value("status", "") == "running" && m.value("cycle", 0) > 20;
  });
  auto [task_status, task] = manager->call("POST", match_target(match, "/tasks"),
                                           R"({"side":"left","kind":"mark","params":{"unum":2}})");
  ASSERT_EQ(task_status, 201) << task.dump();
  EXPECT_GE(task.value("id", 0), 1);
  EXPECT_LE(task.value("id", 0), 49);
  // Handed to left-2 only, in the far corner of the opponents' half: it
  // stays open once left-2 is dead.
  auto [own_status, own_task] = manager->call(
      "POST", match_target(match, "/tasks"),
      R"({"robot":"left-2","kind":"goto","params":{"x":50,"y":30}})");
  ASSERT_EQ(own_status, 201) << own_task.dump();
  const auto own_target =
      match_target(match, "/tasks/" + std::to_string(own_task.value("id", 0)));

  test_http::WebSocketClient stream("127.0.0.1", manager->port());
  ASSERT_TRUE(stream.connect("/api/v1/stream?match=" + std::to_string(match.value("id", 0))));
  auto [kill_status, killed] = manager->call("POST", match_target(match, "/robots/left-2/kill"));
  ASSERT_EQ(kill_status, 202) << killed.dump();
  EXPECT_TRUE(killed.value("killed_by_request", false)) << killed.dump();
  bool saw_killed = false;
  while (auto text = stream.read_text(30s)) {
    const auto message = json::parse(*text);
    if (message.value("type", "") == "process" && message.value("robot", "") == "left-2" &&
        message.value("state", "") == "killed") {
      saw_killed = true;
      break;
    }
  }
  ASSERT_TRUE(saw_killed);
  // Read at once, as a client reacting to the process message would.
  const auto robot = manager->call("GET", match_target(match, "/robots")).second;
  stream.close();
  for (const auto& item : robot["items"]) {
    if (item.value("id", "") == "left-2") {
      EXPECT_EQ(item.value("state", ""), "killed") << item.dump();
      EXPECT_TRUE(item.value("killed_by_request", false));
      EXPECT_EQ(item["exit"].value("signal", 0), SIGKILL);
    }
  }
  // Issue 9: a task for the killed robot answered match.not_running.
  auto [refused_status, refused] = manager->call(
      "POST", match_target(match, "/tasks"), R"({"robot":"left-2","kind":"intercept"})");
  EXPECT_EQ(refused_status, 409) << refused.dump();
  EXPECT_EQ(refused["error"].value("code", ""), "robot.not_running") << refused.dump();
  // Issue 9: a cancelled task read "failed" once the robots reported their
  // own cancel, and a second cancel was a second 202.
  // Far from every robot, so it is still open when the cancel comes.
  auto [cancel_task_status, to_cancel] = manager->call(
      "POST", match_target(match, "/tasks"),
      R"({"side":"left","kind":"goto","params":{"x":50,"y":-30}})");
  ASSERT_EQ(cancel_task_status, 201) << to_cancel.dump();
  const auto cancel_target =
      match_target(match, "/tasks/" + std::to_string(to_cancel.value("id", 0)));
  auto [cancel_status, cancelled] = manager->call("DELETE", cancel_target);
  EXPECT_EQ(cancel_status, 202) << cancelled.dump();
  EXPECT_EQ(cancelled.value("status", ""), "cancelled") << cancelled.dump();
  auto [again_status, again] = manager->call("DELETE", cancel_target);
  EXPECT_EQ(again_status, 409) << again.dump();
  EXPECT_EQ(again["error"].value("code", ""), "task.final") << again.dump();
  EXPECT_NE(again["error"].value("message", "").find("cancelled"), std::string::npos);
  const auto done = manager->wait_for(
      match_target(match), [](const json& m) { return m.value("status", "") == "finished"; });
  EXPECT_EQ(done.value("status", ""), "finished");
  // Issue 9: the finished match showed its tasks underway for ever, and
  // DELETE answered 202 with a new event.
  const auto own = manager->wait_for(
      own_target, [](const json& t) { return t.value("final", false); });
  EXPECT_EQ(own.value("status", ""), "expired") << own.dump();
  EXPECT_EQ(own.value("end_reason", ""), "match finished") << own.dump();
  auto [late_status, late] = manager->call("DELETE", own_target);
  EXPECT_EQ(late_status, 409) << late.dump();
  EXPECT_EQ(late["error"].value("code", ""), "match.not_running") << late.dump();
  const auto kept = manager->call("GET", cancel_target).second;
  EXPECT_EQ(kept.value("status", ""), "cancelled") << kept.dump();
  const auto kills = manager->call("GET", match_target(match, "/events?kind=robot_killed")).second;
  ASSERT_EQ(kills.value("total", 0), 1) << kills.dump();
  EXPECT_EQ(kills["items"][0].value("robot", ""), "left-2");
  const auto summary = manager->call("GET", match_target(match, "/summary")).second;
  ASSERT_EQ(summary["kills"].size(), 1U);
  EXPECT_EQ(summary["tasks"].value("injected", 0), 3);
  EXPECT_EQ(summary["tasks"].value("cancelled", 0), 1) << summary.dump();
  const auto tasks = manager->call("GET", match_target(match, "/tasks")).second;
  for (const auto& listed : tasks["items"]) {
    EXPECT_TRUE(listed.value("final", false)) << listed.dump();
  }
}

// Issue 12: a named team of the teams file that is a command (the suite's
// scripted test team, started like HELIOS base's start.sh) plays HAMR; its
// robots come from the frames, one is killed through the trainer, and what
// it cannot do is a clear 409.
TEST(ManagerTest, ANamedExternalTeamPlaysAndIsKilledThroughTheTrainer) {
  Scratch scratch;
  const auto teams_file = scratch.path() / "teams.json";
  std::ofstream(teams_file)
      << json{{"scripted",
               {{"kind", "command"},
                {"name", "Scripted"},
                {"players", 2},
                {"argv", {"/bin/sh", HAMR_TEST_TEAM_START, HAMR_TEST_TEAM_PATH, "{team}",
                          "{port}", "2"}}}},
              {"missing", {{"kind", "command"}, {"argv", {"/nonexistent/start.sh"}}}}}
             .dump();
  auto manager = ManagerProcess::start(scratch, {"--teams", teams_file.string()});
  ASSERT_TRUE(manager);
  const auto teams = manager->call("GET", "/api/v1/teams").second;
  ASSERT_EQ(teams["items"].size(), 2U) << teams.dump();
  EXPECT_EQ(teams["items"][0].value("name", ""), "missing");
  EXPECT_FALSE(teams["items"][0].value("binary_exists", true));
  EXPECT_EQ(teams["items"][1].value("binary", ""), "/bin/sh");
  EXPECT_TRUE(teams["items"][1].value("binary_exists", false));

  auto [status, match] = manager->call(
      "POST", "/api/v1/matches",
      R"({"server":{"half_time":30,"seed":7},"left":{"name":"HAMR","players":2},
          "right":{"team":"scripted"}})");
  ASSERT_EQ(status, 201) << match.dump();
  EXPECT_EQ(match["config"]["right"].value("registered_as", ""), "scripted") << match.dump();
  EXPECT_EQ(match["right"].value("architecture", ""), "command") << match.dump();
  const auto robots = manager->wait_for(match_target(match, "/robots"), [](const json& list) {
    for (const auto& robot : list["items"]) {
      if (robot.value("id", "") == "right-2") {
        return robot.value("state", "") == "running" && robot["position"].is_object();
      }
    }
    return false;
  });
  for (const auto& robot : robots["items"]) {
    if (robot.value("side", "") == "right") {
      EXPECT_EQ(robot.value("team", ""), "Scripted") << robot.dump();
      EXPECT_TRUE(robot["stamina"].is_number()) << robot.dump();
    }
  }
  auto [task_status, task] = manager->call("POST", match_target(match, "/tasks"),
                                           R"({"side":"right","kind":"intercept"})");
  EXPECT_EQ(task_status, 409) << task.dump();
  EXPECT_EQ(task["error"].value("code", ""), "team.external") << task.dump();
  EXPECT_EQ(manager->call("GET", match_target(match, "/tasks")).second.value("total", -1), 0);
  auto [restart_status, restart] =
      manager->call("POST", match_target(match, "/robots/right-1/restart"));
  EXPECT_EQ(restart_status, 409) << restart.dump();
  EXPECT_EQ(restart["error"].value("code", ""), "team.external") << restart.dump();
  auto [kill_status, killed] = manager->call("POST", match_target(match, "/robots/right-2/kill"));
  ASSERT_EQ(kill_status, 202) << killed.dump();
  EXPECT_TRUE(killed.value("killed_by_request", false)) << killed.dump();
  const auto kills = manager->wait_for(
      match_target(match, "/events?kind=robot_killed"),
      [](const json& list) { return list.value("total", 0) == 1; });
  EXPECT_EQ(kills["items"][0].value("robot", ""), "right-2") << kills.dump();
  const auto done = manager->wait_for(
      match_target(match), [](const json& m) { return m.value("status", "") == "finished"; });
  EXPECT_EQ(done.value("status", ""), "finished") << done.dump();
  const auto after = manager->call("GET", match_target(match, "/robots")).second;
  for (const auto& robot : after["items"]) {
    if (robot.value("id", "") == "right-2") {
      EXPECT_EQ(robot.value("state", ""), "killed") << robot.dump();
      EXPECT_TRUE(robot.value("killed_by_request", false));
    }
  }
  // Its robots' log is the command's output.
  EXPECT_NE(manager->text(match_target(match, "/robots/right-1/log")).find("started Scripted"),
            std::string::npos);
  // A named team whose command does not exist: a failed match with the reason.
  auto [missing_status, missing] = manager->call(
      "POST", "/api/v1/matches",
      R"({"server":{"half_time":5},"left":{"name":"HAMR","players":1},"right":{"team":"missing"}})");
  ASSERT_EQ(missing_status, 201) << missing.dump();
  const auto failed = manager->wait_for(
      match_target(missing), [](const json& m) { return m.value("status", "") == "failed"; });
  EXPECT_NE(failed.value("error", "").find("cannot start team missing (/nonexistent/start.sh)"),
            std::string::npos)
      << failed.dump();
  auto [unknown_status, unknown] =
      manager->call("POST", "/api/v1/matches", R"({"right":{"team":"helios"}})");
  EXPECT_EQ(unknown_status, 400) << unknown.dump();
  manager->process().signal(SIGTERM);
  EXPECT_EQ(manager->process().wait(30s), 0);
}

TEST(ManagerTest, KillOrRestartOfAStartingRobotIsRefusedAsRobotNotRunning) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [status, match] = manager->call("POST", "/api/v1/matches", small_match(300));
  ASSERT_EQ(status, 201) << match.dump();
  // Robots start one after another once the server is ready: the last one
  // is still starting right after the match was created.
  auto [kill_status, refused] = manager->call("POST", match_target(match, "/robots/right-3/kill"));
  EXPECT_EQ(kill_status, 409) << refused.dump();
  EXPECT_EQ(refused["error"].value("code", ""), "robot.not_running") << refused.dump();
  EXPECT_NE(refused["error"].value("message", "").find("right-3"), std::string::npos);
  auto [restart_status, not_yet] =
      manager->call("POST", match_target(match, "/robots/right-3/restart"));
  EXPECT_EQ(restart_status, 409) << not_yet.dump();
  EXPECT_EQ(not_yet["error"].value("code", ""), "robot.not_running") << not_yet.dump();
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 202);
  manager->wait_for(match_target(match),
                    [](const json& m) { return m.value("status", "") == "stopped"; });
}

TEST(ManagerTest, ARestartDuringPlayIsOnePendingRestart) {
  // Issue 9: a restart asked during play_on respawned the robot every 20 ms
  // until the next stoppage, and every further restart was accepted.
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  // Real time: play_on lasts seconds, long enough for two calls.
  auto [status, match] = manager->call(
      "POST", "/api/v1/matches",
      json{{"server", {{"half_time", 60}, {"seed", 7}, {"synch_mode", false}}},
           {"left", {{"name", "HAMR"}, {"players", 2}}},
           {"right", {{"name", "Reactive"}, {"players", 2}}}}
          .dump());
  ASSERT_EQ(status, 201) << match.dump();
  test_http::WebSocketClient stream("127.0.0.1", manager->port());
  ASSERT_TRUE(stream.connect("/api/v1/stream?match=" + std::to_string(match.value("id", 0))));
  json restarted;
  for (int attempt = 0; attempt < 5 && restarted["restart_pending"].is_null(); ++attempt) {
    manager->wait_for(match_target(match), [](const json& m) {
      return m.value("status", "") == "running" && m.value("play_mode", "") == "play_on";
    });
    auto [restart_status, robot] =
        manager->call("POST", match_target(match, "/robots/right-2/restart"));
    ASSERT_EQ(restart_status, 202) << robot.dump();
    restarted = robot;
  }
  ASSERT_TRUE(restarted["restart_pending"].is_string()) << restarted.dump();
  EXPECT_NE(restarted.value("restart_pending", "").find("play_on"), std::string::npos);
  // Play goes on for seconds in real time: the restart is still pending.
  auto [again_status, again] =
      manager->call("POST", match_target(match, "/robots/right-2/restart"));
  EXPECT_EQ(again_status, 409) << again.dump();
  EXPECT_EQ(again["error"].value("code", ""), "robot.restart_pending") << again.dump();
  const auto listed = manager->call("GET", match_target(match, "/robots")).second;
  const auto robots = listed["items"];
  const auto right2 = std::find_if(robots.begin(), robots.end(), [](const json& r) {
    return r.value("id", "") == "right-2";
  });
  ASSERT_NE(right2, robots.end());
  EXPECT_EQ((*right2)["restart_pending"], restarted["restart_pending"]) << right2->dump();
  EXPECT_EQ(right2->value("restarts", 0), 1) << right2->dump();
  for (const auto& robot : robots) {
    if (robot.value("id", "") != "right-2") {
      EXPECT_TRUE(robot["restart_pending"].is_null()) << robot.dump();
    }
  }
  bool streamed = false;
  while (auto text = stream.read_text(30s)) {
    const auto message = json::parse(*text);
    if (message.value("type", "") == "process" && message.value("robot", "") == "right-2" &&
        message["restart_pending"].is_string()) {
      streamed = true;
      break;
    }
  }
  EXPECT_TRUE(streamed);
  // A kill while the restart waits drops it: the robot stays dead (it
  // used to answer 409 robot.not_running and restart anyway).
  auto [kill_status, killed] = manager->call("POST", match_target(match, "/robots/right-2/kill"));
  EXPECT_EQ(kill_status, 202) << killed.dump();
  EXPECT_TRUE(killed["restart_pending"].is_null()) << killed.dump();
  // (The old process's exit may come first, still pending.)
  bool cancelled = false;
  while (auto text = stream.read_text(30s)) {
    const auto message = json::parse(*text);
    if (message.value("type", "") == "process" && message.value("robot", "") == "right-2" &&
        message["restart_pending"].is_null()) {
      cancelled = true;
      break;
    }
  }
  stream.close();
  EXPECT_TRUE(cancelled);
  auto [restart_status, restarted_again] =
      manager->call("POST", match_target(match, "/robots/right-2/restart"));
  EXPECT_EQ(restart_status, 202) << restarted_again.dump();
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 202);
  manager->wait_for(match_target(match),
                    [](const json& m) { return m.value("status", "") == "stopped"; });
  const auto pending =
      manager->call("GET", match_target(match, "/events?kind=restart_pending")).second;
  EXPECT_GE(pending.value("total", 0), 1) << pending.dump();
  const auto dropped =
      manager->call("GET", match_target(match, "/events?kind=restart_cancelled")).second;
  EXPECT_EQ(dropped.value("total", 0), 1) << dropped.dump();
}

TEST(ManagerTest, AServerOptionHamrSimRefusesIsABadRequest) {
  // Issue 9: the match was created, then failed with the reason only in
  // server.log.
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [status, refused] = manager->call(
      "POST", "/api/v1/matches",
      json{{"server", {{"options", {{"server::drop_ball_time", "abc"}}}}}}.dump());
  EXPECT_EQ(status, 400) << refused.dump();
  EXPECT_EQ(refused["error"].value("code", ""), "request.invalid") << refused.dump();
  ASSERT_EQ(refused["error"]["details"].size(), 1U) << refused.dump();
  EXPECT_EQ(refused["error"]["details"][0].value("field", ""),
            "server.options.server::drop_ball_time");
  EXPECT_EQ(refused["error"]["details"][0].value("message", ""),
            "bad value 'abc' for drop_ball_time (expects an integer)");
  EXPECT_EQ(manager->call("GET", "/api/v1/matches").second.value("total", -1), 0);
}

TEST(ManagerTest, TaskOfAKilledHolderIsReawarded) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  // Full teams at the default hearing range (50 m): the auction needs
  // team-mates near the marked opponent, and its relayed bids and claims
  // make the robots agree on the award and notice the holder's death.
  auto [status, match] = manager->call(
      "POST", "/api/v1/matches",
      R"({"server":{"half_time":300,"seed":7},"left":{"players":11},"right":{"players":11}})");
  ASSERT_EQ(status, 201) << match.dump();
  manager->wait_for(match_target(match), [](const json& m) {
    return m.value("status", "") == "running" && m.value("cycle", 0) > 50;
  });
  auto [task_status, task] = manager->call("POST", match_target(match, "/tasks"),
                                           R"({"side":"left","kind":"mark","params":{"unum":9}})");
  ASSERT_EQ(task_status, 201) << task.dump();
  const auto task_target = match_target(match, "/tasks/" + std::to_string(task.value("id", 0)));
  // Underway: the holder itself reported it started (an award may still be
  // revised by a late better bid before that).
  const auto held = manager->wait_for(task_target, [](const json& t) {
    return t.value("status", "") == "underway" && t["assignees"].size() == 1U;
  });
  ASSERT_FALSE(held["assignees"].empty()) << held.dump();
  const int holder = held["assignees"][0].get<int>();
  auto [kill_status, killed] =
      manager->call("POST", match_target(match, "/robots/left-" + std::to_string(holder) + "/kill"));
  ASSERT_EQ(kill_status, 202) << killed.dump();
  const auto reawarded = manager->wait_for(task_target, [holder](const json& t) {
    const auto& assignees = t["assignees"];
    return t.value("reassignments", 0) >= 1 && !assignees.empty() &&
           std::find(assignees.begin(), assignees.end(), json(holder)) == assignees.end();
  });
  EXPECT_GE(reawarded.value("reassignments", 0), 1) << reawarded.dump();
  const auto summary = manager->wait_for(match_target(match, "/summary"), [](const json& s) {
    return s["kills"].size() == 1U && !s["kills"][0]["reawarded_after_cycles"].is_null();
  });
  EXPECT_EQ(summary["kills"][0].value("robot", ""), "left-" + std::to_string(holder));
  EXPECT_EQ(summary["kills"][0]["tasks"], json::array({task.value("id", 0)}));
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 202);
  manager->wait_for(match_target(match),
                    [](const json& m) { return m.value("status", "") == "stopped"; });
}

// A synchronous match's robots run under SCHED_BATCH, so that each one
// woken by its datagram leaves the core to the simulator sending the rest
// of the cycle's; the simulator runs as the manager does.
TEST(ManagerTest, ASynchronousMatchsRobotsRunUnderBatchScheduling) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const json match = start_running_small_match(*manager);
  const auto agents = children_named(manager->pid(), "hamr-agent");
  EXPECT_EQ(agents.size(), 6U);
  for (const pid_t pid : agents) {
    EXPECT_EQ(scheduling_policy(pid), SCHED_BATCH) << pid;
  }
  const auto sims = children_named(manager->pid(), "hamr-sim");
  ASSERT_EQ(sims.size(), 1U);
  EXPECT_EQ(scheduling_policy(sims[0]), SCHED_OTHER);
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 202);
  manager->wait_for(match_target(match),
                    [](const json& m) { return m.value("status", "") == "stopped"; });
}

// The command line of process `pid`, one argument an element.
std::vector<std::string> command_line(pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/cmdline");
  std::vector<std::string> args;
  for (std::string arg; std::getline(file, arg, '\0');) {
    args.push_back(arg);
  }
  return args;
}

bool has_argument(const std::vector<std::string>& args, const std::string& wanted) {
  return std::find(args.begin(), args.end(), wanted) != args.end();
}

TEST(ManagerTest, AHamrSimMatchIsPlayedAndWatchedOverTheLocalTransport) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const json match = start_running_small_match(*manager);
  const auto sims = children_named(manager->pid(), "hamr-sim");
  ASSERT_EQ(sims.size(), 1U);
  EXPECT_TRUE(has_argument(command_line(sims[0]), "hamr::local_sockets=true"));
  const auto agents = children_named(manager->pid(), "hamr-agent");
  EXPECT_EQ(agents.size(), 6U);
  const auto unix_sockets = socket_inodes("unix");
  const auto udp_sockets = socket_inodes("udp");
  for (const pid_t pid : agents) {
    const auto args = command_line(pid);
    const auto transport = std::find(args.begin(), args.end(), "--transport");
    ASSERT_NE(transport, args.end()) << pid;
    ASSERT_NE(std::next(transport), args.end());
    EXPECT_EQ(*std::next(transport), "local");
    // Its one socket to the server is AF_UNIX; it holds no UDP socket.
    const auto sockets = open_sockets(pid);
    EXPECT_TRUE(std::any_of(sockets.begin(), sockets.end(),
                            [&](const std::string& inode) { return unix_sockets.contains(inode); }))
        << pid;
    EXPECT_FALSE(std::any_of(sockets.begin(), sockets.end(),
                             [&](const std::string& inode) { return udp_sockets.contains(inode); }))
        << pid;
  }
  // The manager's own monitor and trainer are local too: it holds no UDP
  // socket at all.
  const auto manager_sockets = open_sockets(manager->pid());
  EXPECT_FALSE(std::any_of(manager_sockets.begin(), manager_sockets.end(),
                           [&](const std::string& inode) { return udp_sockets.contains(inode); }));
  EXPECT_EQ(manager->call("POST", match_target(match, "/stop")).first, 202);
  manager->wait_for(match_target(match),
                    [](const json& m) { return m.value("status", "") == "stopped"; });
}

TEST(ManagerTest, KilledSimulatorFailsTheMatchAndTakesTheRobots) {
  Scratch scratch;
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const json match = start_running_small_match(*manager);
  const auto sims = children_named(manager->pid(), "hamr-sim");
  ASSERT_EQ(sims.size(), 1U);
  const auto agents = children_named(manager->pid(), "hamr-agent");
  EXPECT_EQ(agents.size(), 6U);
  ::kill(sims[0], SIGKILL);
  const auto failed = manager->wait_for(
      match_target(match), [](const json& m) { return m.value("status", "") == "failed"; });
  EXPECT_FALSE(failed["error"].is_null());
  manager->wait_for(match_target(match, "/robots"), [](const json& list) {
    for (const auto& robot : list["items"]) {
      if (robot["pid"].is_number()) {
        return false;
      }
    }
    return true;
  });
  for (const pid_t pid : agents) {
    EXPECT_FALSE(alive(pid)) << pid;
  }
}

TEST(ManagerTest, RestartAfterSigkillAbortsTheMatchAndKeepsItsHistory) {
  Scratch scratch;
  std::vector<pid_t> old_processes;
  json match;
  int events_before = 0;
  {
    auto manager = ManagerProcess::start(scratch);
    ASSERT_TRUE(manager);
    auto created = manager->call("POST", "/api/v1/matches", small_match(300));
    ASSERT_EQ(created.first, 201) << created.second.dump();
    match = created.second;
    manager->wait_for(match_target(match), [](const json& m) {
      return m.value("status", "") == "running" && m.value("cycle", 0) > 30;
    });
    events_before = manager->wait_for(match_target(match, "/events"), [](const json& list) {
      return list.value("total", 0) > 0;
    }).value("total", 0);
    old_processes = children_named(manager->pid(), "hamr-agent");
    for (const pid_t sim : children_named(manager->pid(), "hamr-sim")) {
      old_processes.push_back(sim);
    }
    EXPECT_EQ(old_processes.size(), 7U);
    manager->process().signal(SIGKILL);
    EXPECT_EQ(manager->process().wait(10s), 128 + SIGKILL);
  }
  // The children die with the manager (parent-death signal); wait for it.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  for (const pid_t pid : old_processes) {
    while (alive(pid) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    EXPECT_FALSE(alive(pid)) << "orphan " << pid;
  }
  {
    SQLite::Database db((scratch.path() / "hamr.db").string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("PRAGMA integrity_check").getString(), "ok");
  }
  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const auto aborted = manager->call("GET", match_target(match)).second;
  EXPECT_EQ(aborted.value("status", ""), "aborted");
  EXPECT_EQ(aborted["ports"], match["ports"]) << aborted.dump();
  EXPECT_GT(aborted["ports"].value("player", 0), 0) << aborted.dump();
  const auto events = manager->call("GET", match_target(match, "/events?limit=1000")).second;
  EXPECT_GE(events.value("total", 0), events_before);
  // Issue 9: the aborted match's length is its last cycle in any record
  // (events and telemetry went further than the match row's periodic cycle).
  const auto last_event =
      manager->call("GET", match_target(match, "/events?limit=1&offset=" +
                                                   std::to_string(events.value("total", 1) - 1)))
          .second;
  ASSERT_EQ(last_event["items"].size(), 1U) << last_event.dump();
  EXPECT_EQ(aborted.value("cycle", -1), last_event["items"][0].value("cycle", -2));
  EXPECT_EQ(manager->call("GET", match_target(match, "/summary")).second.value("cycles", -1),
            aborted.value("cycle", -2));
  const auto robots_after = manager->call("GET", match_target(match, "/robots")).second;
  for (const auto& robot : robots_after["items"]) {
    EXPECT_GE(aborted.value("cycle", -1), robot.value("last_cycle", 0)) << robot.dump();
  }
  for (const auto& robot : manager->call("GET", match_target(match, "/robots")).second["items"]) {
    EXPECT_TRUE(robot["pid"].is_null()) << robot.dump();
  }
}

}  // namespace
}  // namespace hamr::server::app
