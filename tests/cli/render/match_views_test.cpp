#include "cli/render/match_views.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

json finished_match() {
  return json::parse(R"({"id":1,"status":"finished","created_at":"2026-12-15T02:00:00Z",
    "started_at":"2026-12-15T02:00:01Z","ended_at":"2026-12-15T02:05:04Z",
    "config":{"server":{"kind":"embedded","synch_mode":true,"half_time":300,"seed":7}},
    "left":{"name":"HAMR","architecture":"hamr","score":2},
    "right":{"name":"Reactive","architecture":"reactive","score":0},
    "cycle":6000,"play_mode":"time_over","error":null,
    "ports":{"player":6000,"trainer":6001,"coach":6002}})");
}

json running_match() {
  json match = finished_match();
  match["id"] = 12;
  match["status"] = "running";
  match["cycle"] = 1234;
  match["play_mode"] = "play_on";
  match["left"]["score"] = 0;
  match["ended_at"] = nullptr;
  return match;
}

TEST(MatchViewsTest, AServerWithoutASeedShowsNone) {
  // Issue 9: an rcssserver match printed "seed 7", which that server never took.
  json match = running_match();
  match["config"]["server"] = {{"kind", "rcssserver"}, {"synch_mode", true}, {"half_time", 300},
                               {"binary", "/opt/rcss/bin/rcssserver"}};
  EXPECT_EQ(match_created(match), "match 12 running: HAMR (hamr) vs Reactive (reactive)\n");
  EXPECT_EQ(match_details(match).find("seed"), std::string::npos) << match_details(match);
}

TEST(MatchViewsTest, CreatedAndStopping) {
  EXPECT_EQ(match_created(running_match()),
            "match 12 running: HAMR (hamr) vs Reactive (reactive), seed 7\n");
  EXPECT_EQ(match_stopping(running_match()), "match 12: stop requested (status running)\n");
}

TEST(MatchViewsTest, ListIsATableWithAPagingFooter) {
  // A match of an experiment names it, its arm and its game.
  json game = running_match();
  game["experiment"] = {{"id", 3}, {"arm", 0}, {"game", 5}};
  EXPECT_EQ(
      match_list(json{{"items", {finished_match(), game}},
                      {"total", 5},
                      {"limit", 2},
                      {"offset", 0}}),
      "ID  STATUS    LEFT         SCORE  RIGHT                CYCLE  EXP/ARM/GAME  CREATED\n"
      " 1  finished  HAMR (hamr)    2:0  Reactive (reactive)   6000  -             "
      "2026-12-15 02:00:00 UTC\n"
      "12  running   HAMR (hamr)    0:0  Reactive (reactive)   1234  3/0/5         "
      "2026-12-15 02:00:00 UTC\n"
      "rows 1-2 of 5 (--offset 2 for more)\n");
}

TEST(MatchViewsTest, EmptyListIsSaidInWords) {
  EXPECT_EQ(match_list(json{{"items", json::array()}, {"total", 0}, {"limit", 100}, {"offset", 0}}),
            "no matches\n");
  EXPECT_EQ(match_list(json{{"items", json::array()}, {"total", 3}, {"limit", 100}, {"offset", 9}}),
            "no matches at offset 9 (total 3)\n");
}

TEST(MatchViewsTest, DetailsOfAFinishedMatch) {
  EXPECT_EQ(match_details(finished_match()),
            "match    1  finished\n"
            "left     HAMR (hamr)  score 2\n"
            "right    Reactive (reactive)  score 0\n"
            "cycle    6000 (10:00)  time_over\n"
            "server   embedded, synchronous, half time 300 s, seed 7\n"
            "ports    player 6000, trainer 6001, coach 6002\n"
            "created  2026-12-15 02:00:00 UTC\n"
            "started  2026-12-15 02:00:01 UTC\n"
            "ended    2026-12-15 02:05:04 UTC\n"
            "ran for  5m 03s\n");
}

TEST(MatchViewsTest, DetailsNameTheExperimentGame) {
  json match = finished_match();
  match["experiment"] = {{"id", 3}, {"arm", 1}, {"game", 5}};
  EXPECT_NE(match_details(match).find("ports       player 6000, trainer 6001, coach 6002\n"
                                      "experiment  3, arm 1, game 5\n"
                                      "created     2026-12-15 02:00:00 UTC\n"),
            std::string::npos)
      << match_details(match);
  match["experiment"] = nullptr;
  EXPECT_EQ(match_details(match), match_details(finished_match()));
}

TEST(MatchViewsTest, DetailsShowWhyAMatchFailed) {
  json match = running_match();
  match["status"] = "failed";
  match["started_at"] = nullptr;
  match["error"] = "hamr-sim exited with code 2";
  match["config"]["server"] = {
      {"kind", "external"}, {"host", "10.0.0.2"}, {"port", 6000}, {"synch_mode", false}};
  match.erase("ports");
  EXPECT_EQ(match_details(match),
            "match    12  failed\n"
            "left     HAMR (hamr)  score 0\n"
            "right    Reactive (reactive)  score 0\n"
            "cycle    1234 (2:03)  play_on\n"
            "server   external, real time, 10.0.0.2:6000\n"
            "ports    -\n"
            "created  2026-12-15 02:00:00 UTC\n"
            "started  -\n"
            "ended    -\n"
            "error    hamr-sim exited with code 2\n");
}

TEST(MatchViewsTest, Summary) {
  const json summary = json::parse(R"({"match":1,"status":"finished","score":{"left":2,"right":0},
    "cycles":6000,
    "messages":{"left":{"coordinator":{"sent":120,"heard":800,"blocked":3}},"right":{}},
    "tasks":{"injected":3,"completed":2,"failed":0,"expired":0,"cancelled":1},
    "kills":[{"robot":"left-6","cycle":812,"tasks":[3],"reawarded_after_cycles":14},
             {"robot":"left-2","cycle":900,"tasks":[],"reawarded_after_cycles":null}],
    "agreement":{"left":{"task_cycles":4364,"disagreed_cycles":8,"disagreement":0.00183318,
                         "max_reawards":1,"tasks":[]},
                 "right":{"task_cycles":0,"disagreed_cycles":0,"disagreement":null,
                          "max_reawards":0,"tasks":[]}},
    "telemetry":{"stored":12345,"dropped":0}})");
  EXPECT_EQ(match_summary(summary),
            "match      1  finished\n"
            "score      left 2 : 0 right\n"
            "cycles     6000 (10:00)\n"
            "tasks      injected 3, completed 2, failed 0, expired 0, cancelled 1\n"
            "telemetry  12345 events stored, 0 dropped\n"
            "\n"
            "messages\n"
            "SIDE  LAYER        SENT  HEARD  BLOCKED\n"
            "left  coordinator   120    800        3\n"
            "\n"
            "kills\n"
            "ROBOT   CYCLE  TASKS  RE-AWARDED AFTER\n"
            "left-6    812  3      14 cycles (1.4 s)\n"
            "left-2    900  -      not re-awarded\n"
            "\n"
            "agreement\n"
            "SIDE  TASK-CYCLES  DISAGREED  SHARE  MOST RE-AWARDS\n"
            "left         4364          8  0.2 %               1\n");
}

TEST(MatchViewsTest, SummaryWithoutMessagesOrKills) {
  const json summary = json::parse(R"({"match":2,"status":"running","score":{"left":0,"right":0},
    "cycles":10,"messages":{"left":{},"right":{}},
    "tasks":{"injected":0,"completed":0,"failed":0,"expired":0,"cancelled":0},
    "kills":[],"telemetry":{"stored":0,"dropped":0}})");
  const auto text = match_summary(summary);
  EXPECT_NE(text.find("messages\n  none recorded\n"), std::string::npos) << text;
  EXPECT_NE(text.find("kills\n  no robot was killed\n"), std::string::npos) << text;
  EXPECT_NE(text.find("agreement\n  no task was awarded\n"), std::string::npos) << text;
}

TEST(MatchViewsTest, Health) {
  EXPECT_EQ(health(json{{"status", "ok"}, {"version", "0.1.0"}, {"matches_running", 1}}),
            "manager ok, version 0.1.0, 1 match running\n");
  EXPECT_EQ(health(json{{"status", "ok"}, {"version", "0.1.0"}, {"matches_running", 0}}),
            "manager ok, version 0.1.0, 0 matches running\n");
}

}  // namespace
}  // namespace hamr::cli::render
