#include "server/store/recorder.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/store/store_fixture.hpp"

namespace hamr::server::store {
namespace {

using nlohmann::json;

class RecorderTest : public testing::StoreFixture {
 protected:
  json history(HistoryKind kind, HistoryFilter filter = {}) {
    auto list = queries_->history(match_, kind, filter, Page{});
    EXPECT_TRUE(list) << list.error().message;
    return list ? (*list)["items"] : json::array();
  }
  json robot(const std::string& id) {
    auto row = queries_->robot(match_, id);
    EXPECT_TRUE(row) << row.error().message;
    return row ? *row : json();
  }
  int inject(const std::string& side = "left") {
    NewTask task;
    task.side = side;
    task.kind = "mark";
    task.params = {{"unum", 9}};
    task.created_cycle = 10;
    auto id = writer_->call([&](Recorder& r) { return r.create_task(match_, task); }).get();
    EXPECT_TRUE(id) << id.error().message;
    return id.value_or(0);
  }
};

TEST_F(RecorderTest, MapsUtilityBidAwardToTheirTables) {
  emit("left-2", 12, {{"event", "utility"}, {"what", "task"}, {"target", 3}, {"utility", 75.5},
                      {"wire", 75}});
  emit("left-2", 12, {{"event", "bid"}, {"own", false}, {"task", 3}, {"unum", 3}, {"utility", 80}});
  emit("left-2", 32, {{"event", "award"}, {"assignees", {3}}, {"reassigned", false},
                      {"self", false}, {"task", 3}});
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(history(HistoryKind::Utilities),
            json::parse(R"([{"cycle":12,"robot":"left-2","what":"task","target":3,
                             "utility":75.5,"wire":75}])"));
  EXPECT_EQ(history(HistoryKind::Bids),
            json::parse(R"([{"cycle":12,"robot":"left-2","task":3,"bidder":3,"utility":80.0,
                             "own":false}])"));
  EXPECT_EQ(history(HistoryKind::Awards),
            json::parse(R"([{"cycle":32,"robot":"left-2","task":3,"assignees":[3],
                             "reassigned":false,"self":false}])"));
}

TEST_F(RecorderTest, MapsSayHeardBlockedToMessages) {
  emit("left-1", 12, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"},
                      {"text", "c4Bid375"}});
  emit("left-1", 12, {{"event", "blocked"}, {"kind", "ball_status"}, {"layer", "controller"},
                      {"text", "c49494949"}});
  emit("left-2", 13, {{"event", "heard"}, {"decoded", true}, {"from", 1}, {"kind", "bid"},
                      {"text", "c4Bid375"}});
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(history(HistoryKind::Messages), json::parse(R"([
    {"cycle":12,"robot":"left-1","direction":"sent","layer":"coordinator","kind":"bid",
     "text":"c4Bid375","from":null},
    {"cycle":12,"robot":"left-1","direction":"blocked","layer":"controller","kind":"ball_status",
     "text":"c49494949","from":null},
    {"cycle":13,"robot":"left-2","direction":"heard","layer":null,"kind":"bid",
     "text":"c4Bid375","from":1}])"));
}

TEST_F(RecorderTest, MapsOtherKindsToEvents) {
  emit("left-1", 140, {{"event", "replan"}, {"layer", "deliberator"}, {"reason", "deadline"}});
  emit("left-1", 0, {{"event", "play"}, {"formation", "4-4-2"}, {"situation", "kick_off_us"}});
  emit("left-1", 5, {{"event", "control_error"}, {"code", "control.bad_field"},
                     {"message", "field \"id\": must be in 0..99"}});
  emit("left-1", 6000, {{"event", "exit"}, {"reason", "time_over"}});
  EXPECT_TRUE(writer_->flush());
  const auto events = history(HistoryKind::Events, {.robot = "left-1"});
  // robot_started (cycle 0, from the fixture), play, control_error, replan, exit.
  ASSERT_EQ(events.size(), 5U);
  EXPECT_EQ(events[0]["kind"], "robot_started");
  EXPECT_EQ(events[1], json::parse(R"({"cycle":0,"robot":"left-1","kind":"play",
                                       "data":{"formation":"4-4-2","situation":"kick_off_us"}})"));
  EXPECT_EQ(events[2]["data"]["code"], "control.bad_field");
  EXPECT_EQ(events[3]["data"], json::parse(R"({"layer":"deliberator","reason":"deadline"})"));
  EXPECT_EQ(events[4]["kind"], "exit");
  EXPECT_EQ(robot("left-1")["last_cycle"], 6000);
}

TEST_F(RecorderTest, CycleStatsRecordDecisionTimeAndHeldTask) {
  emit("right-2", 12, {{"event", "cycle_stats"}, {"decision_us", 131}, {"dropped", 0},
                       {"situation", "play_on"}, {"task", 51}});
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(robot("right-2")["task"], 51);
  EXPECT_EQ(robot("right-2")["last_cycle"], 12);
  auto db = Database::open(writer_->uri(), Database::Mode::Read);
  ASSERT_TRUE(db);
  EXPECT_EQ(db->sqlite()
                .execAndGet("SELECT decision_us FROM cycle_stats WHERE side = 'right' AND "
                            "unum = 2 AND cycle = 12")
                .getInt(),
            131);
  emit("right-2", 13, {{"event", "cycle_stats"}, {"decision_us", 90}, {"dropped", 0},
                       {"situation", "play_on"}, {"task", nullptr}});
  EXPECT_TRUE(writer_->flush());
  EXPECT_TRUE(robot("right-2")["task"].is_null());
}

TEST_F(RecorderTest, TaskStateLatestCycleWins) {
  const int task = inject();
  ASSERT_EQ(task, 1);
  auto state = [&](const std::string& robot, int cycle, const char* from, const char* to,
                   json assignees, bool reassigned = false) {
    emit(robot, cycle, {{"event", "task_state"}, {"task", task},
                        {"from", from ? json(from) : json(nullptr)}, {"to", to},
                        {"assignees", assignees}, {"reassigned", reassigned}, {"reason", ""}});
  };
  state("left-1", 11, nullptr, "bidding", json::array());
  state("left-2", 31, "bidding", "awarded", {3});
  state("left-1", 30, "bidding", "awarded", {3});  // late report of an earlier cycle
  state("left-3", 40, "awarded", "underway", {3});
  state("left-1", 140, "underway", "bidding", json::array());
  state("left-2", 140, "underway", "bidding", json::array());
  state("left-1", 150, "bidding", "awarded", {2}, true);
  state("left-2", 150, "bidding", "awarded", {2}, true);
  EXPECT_TRUE(writer_->flush());
  auto row = queries_->task(match_, task);
  ASSERT_TRUE(row) << row.error().message;
  EXPECT_EQ((*row)["status"], "awarded");
  EXPECT_EQ((*row)["assignees"], json({2}));
  EXPECT_EQ((*row)["awarded_cycle"], 30);
  EXPECT_TRUE((*row)["ended_cycle"].is_null());
  EXPECT_EQ((*row)["reassignments"], 1);  // two robots reported the one reassignment
  ASSERT_EQ((*row)["events"].size(), 8U);
  EXPECT_EQ((*row)["events"][0], json::parse(R"({"cycle":11,"robot":"left-1","from":null,
      "to":"bidding","assignees":[],"reassigned":false,"reason":"","applied":true})"));
  EXPECT_EQ((*row)["events"][1]["cycle"], 30);

  state("left-2", 160, "awarded", "completed", {2});
  state("left-1", 155, "awarded", "underway", {2});  // older than the completion
  EXPECT_TRUE(writer_->flush());
  row = queries_->task(match_, task);
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)["status"], "completed");
  EXPECT_EQ((*row)["ended_cycle"], 160);
}

TEST_F(RecorderTest, KillRecordsEveryTaskTheRobotHeldInAnyView) {
  auto state = [&](int task, const std::string& robot, int cycle, const char* to,
                   json assignees) {
    emit(robot, cycle, {{"event", "task_state"}, {"task", task}, {"from", nullptr}, {"to", to},
                        {"assignees", assignees}, {"reassigned", false}, {"reason", ""}});
  };
  // Its own view: underway, while a team-mate's later report awards it elsewhere.
  const int own_view = inject();
  state(own_view, "left-3", 40, "underway", {3});
  state(own_view, "left-5", 41, "awarded", {5});
  // The team's latest view, which its own reports never showed.
  const int team_view = inject();
  state(team_view, "left-1", 42, "awarded", {3});
  // Held once, then lost by its own later report.
  const int lost = inject();
  state(lost, "left-3", 20, "underway", {3});
  state(lost, "left-3", 30, "bidding", json::array());
  // Awarded to it by a team-mate after the kill's cycle (its last bid), a
  // line that may or may not be in when the exit is written (issue 14).
  const int late = inject();
  state(late, "left-1", 47, "awarded", {3});
  EXPECT_TRUE(writer_->flush());
  auto killed = writer_
                    ->call([&](Recorder& r) {
                      return r.robot_exited(match_, RobotId{"left", 3},
                                            {.signal = 9, .cycle = 45, .killed_by_request = true});
                    })
                    .get();
  ASSERT_TRUE(killed) << killed.error().message;
  const auto events = history(HistoryKind::Events, {.kind = "robot_killed"});
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0]["data"]["tasks"], json::array({own_view, team_view}));
}

TEST(RecorderRowsTest, EveryOtherWriteSeesTheTelemetryIngestedBeforeIt) {
  // A Recorder of its own (no writer, no apply_counters): the kill must find
  // the task named by the cycle_stats line ingested just before it.
  auto db = Database::open(":memory:", Database::Mode::Write);
  ASSERT_TRUE(db) << db.error().message;
  Recorder recorder(*db);
  const auto match = recorder.create_match(testing::new_match("A", "hamr", "B", "reactive"));
  ASSERT_TRUE(match) << match.error().message;
  const RobotId robot{"left", 2};
  ASSERT_TRUE(recorder.add_robot(*match, {robot, "A", false}));
  ASSERT_TRUE(recorder.robot_started(*match, robot, 1002, 0));
  ASSERT_TRUE(recorder.ingest(*match, "left-2",
                              R"({"cycle":50,"decision_us":10,"dropped":0,"event":"cycle_stats",)"
                              R"("robot":2,"situation":"play_on","task":7,"team":"A"})"));
  ASSERT_TRUE(recorder.robot_exited(*match, robot,
                                    {.signal = 9, .cycle = 51, .killed_by_request = true}));
  EXPECT_EQ(db->sqlite()
                .execAndGet("SELECT data FROM events WHERE kind = 'robot_killed'")
                .getString(),
            R"({"code":null,"signal":9,"tasks":[7]})");
  EXPECT_EQ(db->sqlite().execAndGet("SELECT COUNT(*) FROM cycle_stats").getInt(), 1);
}

TEST_F(RecorderTest, TelemetryEndAndOverflowCountAgentDrops) {
  emit("left-3", 90, {{"event", "telemetry_overflow"}, {"dropped", 3}, {"dropped_total", 3}});
  emit("left-3", 95, {{"event", "cycle_stats"}, {"decision_us", 10}, {"dropped", 5},
                      {"situation", "play_on"}, {"task", nullptr}});
  EXPECT_TRUE(writer_->flush());
  auto summary = queries_->summary(match_);
  ASSERT_TRUE(summary);
  EXPECT_EQ((*summary)["telemetry"]["dropped"], 5);
  emit("left-3", 6000, {{"event", "telemetry_end"}, {"dropped", 7}, {"sent", 2}});
  EXPECT_TRUE(writer_->flush());
  summary = queries_->summary(match_);
  ASSERT_TRUE(summary);
  EXPECT_EQ((*summary)["telemetry"]["dropped"], 7);
  EXPECT_EQ((*summary)["telemetry"]["stored"], 3);
  auto db = Database::open(writer_->uri(), Database::Mode::Read);
  ASSERT_TRUE(db);
  EXPECT_EQ(db->sqlite()
                .execAndGet("SELECT agent_sent FROM robot_runs WHERE side = 'left' AND unum = 3")
                .getInt(),
            2);
  const auto events = history(HistoryKind::Events, {.kind = "telemetry_end"});
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0]["data"], json::parse(R"({"dropped":7,"sent":2})"));
}

TEST_F(RecorderTest, BadLinesAreCountedAndStored) {
  ASSERT_TRUE(writer_->submit(match_, "left-1", "not json at all"));
  ASSERT_TRUE(writer_->submit(match_, "left-1", "[1,2]"));
  ASSERT_TRUE(writer_->submit(match_, "left-1", R"({"event":"bid","cycle":"twelve"})"));
  ASSERT_TRUE(writer_->submit(match_, "left-1", R"({"event":"bid","cycle":12,"task":"x"})"));
  ASSERT_TRUE(writer_->submit(match_, "left-1", std::string("{\"a\":\"\xff\xfe\"}")));
  emit("left-1", 20, {{"event", "award"}, {"assignees", "everyone"}, {"reassigned", false},
                      {"self", false}, {"task", 3}});
  EXPECT_TRUE(writer_->flush());
  const auto events = history(HistoryKind::Events, {.kind = "bad_telemetry"});
  ASSERT_EQ(events.size(), 6U);
  EXPECT_EQ(events[0]["data"]["line"], "not json at all");
  EXPECT_EQ(events[0]["data"]["reason"], "not JSON");
  EXPECT_EQ(events[1]["data"]["reason"], "not a JSON object");
  EXPECT_TRUE(history(HistoryKind::Bids).empty());
  EXPECT_TRUE(history(HistoryKind::Awards).empty());
  EXPECT_EQ(writer_->stats().bad_lines, 6U);
  auto db = Database::open(writer_->uri(), Database::Mode::Read);
  ASSERT_TRUE(db);
  EXPECT_EQ(db->sqlite()
                .execAndGet("SELECT bad_lines FROM robots WHERE side = 'left' AND unum = 1")
                .getInt(),
            6);
}

TEST_F(RecorderTest, TelemetryOfAnUnknownRobotIsNotStored) {
  ASSERT_TRUE(writer_->submit(match_, "left-9", R"({"event":"exit","cycle":1})"));
  ASSERT_TRUE(writer_->submit(match_, "centre-1", R"({"event":"exit","cycle":1})"));
  ASSERT_TRUE(writer_->submit(match_ + 100, "left-1", R"({"event":"exit","cycle":1})"));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(writer_->stats().failed, 3U);
  EXPECT_TRUE(history(HistoryKind::Events, {.kind = "exit"}).empty());
}

TEST_F(RecorderTest, TaskIdsPerSideAndLimit) {
  EXPECT_EQ(inject("left"), 1);
  EXPECT_EQ(inject("right"), 51);
  EXPECT_EQ(inject("left"), 2);
  for (int i = 3; i <= 49; ++i) EXPECT_EQ(inject("left"), i);
  NewTask task;
  task.side = "left";
  task.kind = "goto";
  auto full = writer_->call([&](Recorder& r) { return r.create_task(match_, task); }).get();
  ASSERT_FALSE(full);
  EXPECT_EQ(full.error().code, kTaskLimit);
  task.side = "right";
  auto right = writer_->call([&](Recorder& r) { return r.create_task(match_, task); }).get();
  ASSERT_TRUE(right);
  EXPECT_EQ(*right, 52);
}

TEST_F(RecorderTest, CancelTaskEndsIt) {
  const int task = inject();
  auto done = writer_->call([&](Recorder& r) { return r.cancel_task(match_, task, 77); }).get();
  ASSERT_TRUE(done) << done.error().message;
  auto row = queries_->task(match_, task);
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)["status"], "cancelled");
  EXPECT_EQ((*row)["ended_cycle"], 77);
  ASSERT_EQ((*row)["events"].size(), 1U);
  EXPECT_TRUE((*row)["events"][0]["robot"].is_null());
  EXPECT_EQ((*row)["events"][0]["from"], "queued");
  auto missing = writer_->call([&](Recorder& r) { return r.cancel_task(match_, 40, 1); }).get();
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, kTaskNotFound);
}

TEST_F(RecorderTest, ProcessLifecycle) {
  const RobotId slot{"left", 2};
  auto killed = writer_
                    ->call([&](Recorder& r) {
                      return r.robot_exited(match_, slot,
                                            {.code = std::nullopt, .signal = 9, .cycle = 812,
                                             .killed_by_request = true});
                    })
                    .get();
  ASSERT_TRUE(killed) << killed.error().message;
  auto row = robot("left-2");
  EXPECT_EQ(row["state"], "killed");
  EXPECT_TRUE(row["pid"].is_null());
  EXPECT_EQ(row["killed_by_request"], true);
  EXPECT_EQ(row["exit"], json::parse(R"({"code":null,"signal":9,"cycle":812})"));

  auto restarted =
      writer_->call([&](Recorder& r) { return r.robot_started(match_, slot, 4242, 820); }).get();
  ASSERT_TRUE(restarted);
  row = robot("left-2");
  EXPECT_EQ(row["state"], "running");
  EXPECT_EQ(row["pid"], 4242);
  EXPECT_EQ(row["restarts"], 1);
  EXPECT_EQ(row["killed_by_request"], false);
  EXPECT_TRUE(row["exit"].is_null());

  auto exited = writer_
                    ->call([&](Recorder& r) {
                      return r.robot_exited(match_, slot, {.code = 0, .cycle = 6000});
                    })
                    .get();
  ASSERT_TRUE(exited);
  EXPECT_EQ(robot("left-2")["state"], "exited");
  const auto events = history(HistoryKind::Events, {.robot = "left-2"});
  ASSERT_EQ(events.size(), 4U);
  EXPECT_EQ(events[0]["kind"], "robot_started");
  EXPECT_EQ(events[1]["kind"], "robot_killed");
  EXPECT_EQ(events[2]["kind"], "robot_restarted");
  EXPECT_EQ(events[2]["data"]["pid"], 4242);
  EXPECT_EQ(events[3]["data"], json::parse(R"({"code":0,"signal":null})"));

  auto unknown = writer_->call([&](Recorder& r) {
    return r.robot_started(match_, RobotId{"right", 11}, 1, 0);
  }).get();
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, kRobotNotFound);
}

TEST_F(RecorderTest, MarkInterruptedMatchesAbortsThem) {
  const auto finished = create_match("A", "hamr", "B", "hamr");
  writer_->call([&](Recorder& r) {
    EXPECT_TRUE(r.update_match(match_, {.status = "running", .started_at = "now", .cycle = 300}));
    EXPECT_TRUE(r.update_match(finished, {.status = "finished", .ended_at = "now"}));
  }).get();
  auto aborted = writer_->call([](Recorder& r) { return r.mark_interrupted_matches(); }).get();
  ASSERT_TRUE(aborted);
  EXPECT_EQ(*aborted, 1);
  auto row = queries_->match(match_);
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)["status"], "aborted");
  EXPECT_FALSE((*row)["ended_at"].is_null());
  EXPECT_EQ((*row)["error"], "manager restarted");
  EXPECT_EQ(robot("left-1")["state"], "exited");
  EXPECT_TRUE(robot("left-1")["pid"].is_null());
  const auto events = history(HistoryKind::Events, {.kind = "match_aborted"});
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0]["cycle"], 300);
  EXPECT_TRUE(events[0]["robot"].is_null());
  EXPECT_EQ((*queries_->match(finished))["status"], "finished");
}

TEST_F(RecorderTest, UpdateMatchAndStamina) {
  auto updated = writer_->call([&](Recorder& r) {
    return r.update_match(match_, {.left_score = 2, .cycle = 1234, .play_mode = "play_on"});
  }).get();
  ASSERT_TRUE(updated);
  auto stamina = writer_->call([&](Recorder& r) {
    return r.set_robot_stamina(match_, RobotId{"left", 1}, 7800.0);
  }).get();
  ASSERT_TRUE(stamina);
  const auto row = *queries_->match(match_);
  EXPECT_EQ(row["left"]["score"], 2);
  EXPECT_EQ(row["cycle"], 1234);
  EXPECT_EQ(row["play_mode"], "play_on");
  EXPECT_EQ(robot("left-1")["stamina"], 7800.0);
  auto missing = writer_->call([&](Recorder& r) {
    return r.update_match(999, {.cycle = 1});
  }).get();
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, kMatchNotFound);
}

TEST_F(RecorderTest, UpdateMatchStoresLeasedPorts) {
  auto updated = writer_->call([&](Recorder& r) {
    return r.update_match(match_, {.player_port = 7100, .trainer_port = 7101, .coach_port = 7102});
  }).get();
  ASSERT_TRUE(updated);
  const auto row = *queries_->match(match_);
  EXPECT_EQ(row["ports"], json::parse(R"({"player":7100,"trainer":7101,"coach":7102})"));
  writer_->call([&](Recorder& r) { return r.update_match(match_, {.cycle = 5}); }).get();
  EXPECT_EQ((*queries_->match(match_))["ports"]["player"], 7100);
}

TEST_F(RecorderTest, CloseUnstartedRobotsEndsOnlyThoseThatNeverRan) {
  const auto failed = writer_->call([&](Recorder& r) -> Result<std::int64_t> {
    const NewMatch row = testing::new_match("A", "hamr", "B", "hamr");
    auto id = r.create_match(row);
    if (!id) return id;
    EXPECT_TRUE(r.add_robot(*id, {RobotId{"left", 1}, "A", true}));
    EXPECT_TRUE(r.add_robot(*id, {RobotId{"left", 2}, "A", false}));
    EXPECT_TRUE(r.robot_started(*id, RobotId{"left", 1}, 4242, 0));
    return id;
  }).get();
  ASSERT_TRUE(failed);
  auto closed =
      writer_->call([&](Recorder& r) { return r.close_unstarted_robots(*failed); }).get();
  ASSERT_TRUE(closed);
  EXPECT_EQ(*closed, 1);
  const auto never_ran = *queries_->robot(*failed, "left-2");
  EXPECT_EQ(never_ran["state"], "exited");
  EXPECT_TRUE(never_ran["pid"].is_null());
  EXPECT_TRUE(never_ran["exit"].is_null());
  EXPECT_EQ((*queries_->robot(*failed, "left-1"))["state"], "running");
}

}  // namespace
}  // namespace hamr::server::store
