#include "server/app/match_recorder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "server/match/frame.hpp"
#include "server/match/match_state.hpp"
#include "server/net/subscriber.hpp"
#include "server/store/queries.hpp"
#include "server/store/recorder.hpp"
#include "server/store/telemetry_writer.hpp"
#include "tests/server/store/two_teams.hpp"

namespace hamr::server::app {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// Receives a match topic's messages and, at the moment each arrives, runs a
// check of its own (what a client reacting to the stream would read).
class CheckingSubscriber : public net::Subscriber {
 public:
  using Check = std::function<void(const json&)>;
  explicit CheckingSubscriber(Check check) : check_(std::move(check)) {}

  void deliver(const net::HubMessage& message) override {
    const auto parsed = json::parse(*message.text);
    check_(parsed);
    std::lock_guard lock(mutex_);
    messages_.push_back(parsed);
  }
  [[nodiscard]] net::SubscriberStats stats() const override { return {}; }

  std::vector<json> of_type(const std::string& type) const {
    std::lock_guard lock(mutex_);
    std::vector<json> found;
    for (const auto& message : messages_) {
      if (message.value("type", "") == type) {
        found.push_back(message);
      }
    }
    return found;
  }

 private:
  Check check_;
  mutable std::mutex mutex_;
  std::vector<json> messages_;
};

// A MatchRecorder over an in-memory store whose writer waits a long batch
// window, so whatever is only post()ed stays uncommitted during a test:
// what a query sees was committed on purpose.
class MatchRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store::WriterOptions options;
    options.batch_window = 30s;
    auto writer = store::TelemetryWriter::open(":memory:", options);
    ASSERT_TRUE(writer) << writer.error().message;
    writer_ = std::move(*writer);
    auto queries = store::Queries::open(writer_->uri());
    ASSERT_TRUE(queries) << queries.error().message;
    queries_ = std::move(*queries);
    auto id = writer_->call([](store::Recorder& r) -> store::Result<std::int64_t> {
      auto created = r.create_match(store::testing::two_teams("HAMR", "hamr", "Reactive", "reactive"));
      for (int unum = 1; unum <= 2 && created; ++unum) {
        EXPECT_TRUE(r.add_robot(*created, {store::RobotId{"left", unum}, "HAMR", unum == 1}));
        EXPECT_TRUE(
            r.add_robot(*created, {store::RobotId{"right", unum}, "Reactive", unum == 1}));
      }
      return created;
    }).get();
    ASSERT_TRUE(id) << id.error().message;
    match_ = *id;
    recorder_ = std::make_shared<MatchRecorder>(
        match_, *writer_, hub_, [](std::int64_t, int) { return std::optional<json>(); },
        [](std::function<void()> job) { job(); });
  }

  void subscribe(CheckingSubscriber::Check check) {
    subscriber_ = std::make_shared<CheckingSubscriber>(std::move(check));
    hub_.subscribe(match_topic(match_), subscriber_);
  }

  match::MatchInfo info(match::MatchStatus status, int cycle) const {
    match::MatchInfo info;
    info.id = match_;
    info.status = status;
    info.cycle = cycle;
    info.player_port = 7100;
    info.trainer_port = 7101;
    info.coach_port = 7102;
    return info;
  }

  static match::Frame frame(int cycle, double stamina) {
    match::Frame frame;
    frame.cycle = cycle;
    frame.play_mode = rcss::PlayMode::PlayOn;
    frame.left_team = "HAMR";
    frame.right_team = "Reactive";
    match::FramePlayer player;
    player.side = rcss::Side::Left;
    player.unum = 2;
    player.stamina = stamina;
    frame.players.push_back(player);
    return frame;
  }

  json robot(const std::string& id) {
    auto row = queries_->robot(match_, id);
    EXPECT_TRUE(row) << row.error().message;
    return row ? *row : json();
  }

  net::EventHub hub_;
  std::unique_ptr<store::TelemetryWriter> writer_;
  std::unique_ptr<store::Queries> queries_;
  std::int64_t match_ = 0;
  std::shared_ptr<MatchRecorder> recorder_;
  std::shared_ptr<CheckingSubscriber> subscriber_;
};

TEST_F(MatchRecorderTest, StatusIsReadableWhenItsMessageArrives) {
  int checked = 0;
  subscribe([&](const json& message) {
    if (message.value("type", "") != "status") {
      return;
    }
    ++checked;
    const std::string status = message.value("status", "");
    const auto row = queries_->match(match_);
    ASSERT_TRUE(row);
    EXPECT_EQ((*row)["status"], status);
    EXPECT_EQ((*row)["cycle"], message["cycle"]);
    store::MatchFilter filter;
    filter.status = status;
    const auto list = queries_->list_matches(filter, store::Page{});
    ASSERT_TRUE(list);
    EXPECT_EQ((*list)["total"], 1) << status;
    const auto summary = queries_->summary(match_);
    ASSERT_TRUE(summary);
    EXPECT_EQ((*summary)["status"], status);
  });
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  // Committed with the next change, the first would read as the second.
  EXPECT_TRUE(writer_->flush());
  recorder_->on_status(info(match::MatchStatus::Finished, 100));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(checked, 2);
}

// The runner's strand does not wait for the store (issue 11: K parallel
// matches on two I/O threads queued behind each other's commits): with the
// writer busy, a status change returns at once and its message goes out
// only once the change is committed.
TEST_F(MatchRecorderTest, AStatusChangeDoesNotWaitForTheStore) {
  std::vector<std::string> seen;
  subscribe([&](const json& message) {
    if (message.value("type", "") == "status") {
      seen.push_back(message.value("status", ""));
      EXPECT_EQ((*queries_->match(match_))["status"], message["status"]);
    }
  });
  auto gate = std::make_shared<std::promise<void>>();
  writer_->post([busy = gate->get_future().share()](store::Recorder&) { busy.wait(); });
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  EXPECT_TRUE(seen.empty());
  gate->set_value();
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(seen, std::vector<std::string>{"running"});
}

// The manager's experiments learn a match ended once its final status is
// stored and published.
TEST_F(MatchRecorderTest, TheEndIsToldAfterTheFinalStatusIsPublished) {
  std::vector<std::string> order;
  subscribe([&](const json& message) {
    if (message.value("type", "") == "status") {
      order.push_back("status " + message.value("status", ""));
    }
  });
  auto recorder = std::make_shared<MatchRecorder>(
      match_, *writer_, hub_, [](std::int64_t, int) { return std::optional<json>(); },
      [](std::function<void()> job) { job(); },
      [&](const match::MatchInfo& ended, const experiment::PossessionTally&) {
        order.push_back("ended " + std::string(match::to_string(ended.status)));
        EXPECT_EQ((*queries_->match(match_))["status"], "finished");
      });
  recorder->on_status(info(match::MatchStatus::Running, 0));
  recorder->on_status(info(match::MatchStatus::Finished, 100));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(order, (std::vector<std::string>{"status running", "status finished",
                                             "ended finished"}));
}

TEST_F(MatchRecorderTest, TelemetryIsPublishedExceptCycleStatsHeardAndNonObjects) {
  subscribe([](const json&) {});
  const std::vector<std::string> lines = {
      R"({"blocked":{},"cycle":3,"decision_us":20,"dropped":0,"event":"cycle_stats","robot":1,"situation":"play_on","task":null,"team":"HAMR"})",
      R"({"cycle":3,"decoded":true,"event":"heard","from":2,"kind":"ball_status","robot":1,"team":"HAMR","text":"aa4"})",
      R"({"cycle":3,"event":"say","kind":"ball_status","layer":"coordinator","robot":1,"team":"HAMR","text":"aa4"})",
      "not json",
      "[1,2]",
      // "event" is not a string: published as the line says, as any other kind.
      R"({"cycle":4,"event":7,"robot":1,"team":"HAMR"})",
      R"({"cycle":5,"event":"replan","layer":"sequencer","reason":"no_play","robot":1,"team":"HAMR"})"};
  for (const auto& line : lines) {
    recorder_->on_telemetry(match_, "left-1", line);
  }
  const auto published = subscriber_->of_type("telemetry");
  ASSERT_EQ(published.size(), 3U);
  EXPECT_EQ(published[0]["robot"], "left-1");
  EXPECT_EQ(published[0]["event"], json::parse(lines[2]));
  EXPECT_EQ(published[1]["event"]["event"], 7);
  EXPECT_EQ(published[2]["event"]["reason"], "no_play");
}

TEST_F(MatchRecorderTest, UnwatchedMatchStoresEverythingAndStreamsFromTheSubscription) {
  const std::string say =
      R"({"cycle":3,"event":"say","kind":"ball_status","layer":"coordinator","robot":1,"team":"HAMR","text":"aa4"})";
  // Nobody subscribes yet: nothing is built for the stream, all is stored.
  recorder_->on_telemetry(match_, "left-1", say);
  recorder_->on_frame(match_, frame(3, 7000.0));
  subscribe([](const json&) {});
  recorder_->on_telemetry(match_, "left-1", say);
  recorder_->on_frame(match_, frame(4, 6999.0));
  EXPECT_EQ(subscriber_->of_type("telemetry").size(), 1U);
  const auto frames = subscriber_->of_type("frame");
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0]["cycle"], 4);
  recorder_->on_status(info(match::MatchStatus::Finished, 4));
  EXPECT_TRUE(writer_->flush());
  const auto messages = queries_->history(match_, store::HistoryKind::Messages, {}, {});
  ASSERT_TRUE(messages) << messages.error().message;
  EXPECT_EQ((*messages)["total"], 2);
  EXPECT_EQ(robot("left-2")["stamina"], 6999.0);
}

TEST_F(MatchRecorderTest, LeasedPortsAreStored) {
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  EXPECT_TRUE(writer_->flush());
  const auto row = queries_->match(match_);
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)["ports"], json::parse(R"({"player":7100,"trainer":7101,"coach":7102})"));
}

TEST_F(MatchRecorderTest, ProcessChangeIsReadableWhenItsMessageArrives) {
  int checked = 0;
  subscribe([&](const json& message) {
    if (message.value("type", "") != "process") {
      return;
    }
    ++checked;
    EXPECT_EQ(robot(message.value("robot", ""))["state"], message["state"]);
    EXPECT_EQ(robot(message.value("robot", ""))["pid"], message["pid"]);
  });
  match::RobotInfo left2;
  left2.id = "left-2";
  left2.unum = 2;
  left2.state = match::RobotState::Running;
  left2.pid = 4242;
  recorder_->on_process(match_, left2);
  // Each message goes out once its change is committed; a change queued
  // before that may be committed with it (a reader sees the newer state).
  EXPECT_TRUE(writer_->flush());
  left2.state = match::RobotState::Killed;
  left2.pid.reset();
  left2.killed_by_request = true;
  left2.exit = match::RobotExit{std::nullopt, 9, 30};
  recorder_->on_process(match_, left2);
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(checked, 2);
  EXPECT_TRUE(robot("left-2")["killed_by_request"].get<bool>());
}

TEST_F(MatchRecorderTest, StaminaFromFramesIsKeptWithoutAWritePerFrame) {
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  for (int cycle = 1; cycle <= 150; ++cycle) {
    recorder_->on_frame(match_, frame(cycle, 8000.0 - cycle));
  }
  EXPECT_TRUE(writer_->flush());
  // Written with the match row: at the first frame and kCycleUpdate later.
  EXPECT_EQ(robot("left-2")["stamina"], 8000.0 - 101);
  EXPECT_TRUE(robot("left-1")["stamina"].is_null());
  recorder_->on_status(info(match::MatchStatus::Finished, 150));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(robot("left-2")["stamina"], 8000.0 - 150);
}

TEST_F(MatchRecorderTest, SummaryCyclesAreTheLastCycle) {
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  for (int cycle = 1; cycle <= 60; ++cycle) {
    recorder_->on_frame(match_, frame(cycle, 8000.0));
  }
  recorder_->on_status(info(match::MatchStatus::Finished, 100));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ((*queries_->summary(match_))["cycles"], 100);
}

TEST_F(MatchRecorderTest, SummaryCyclesTakeLateFramesOverAnEarlierStatusCycle) {
  recorder_->on_status(info(match::MatchStatus::Running, 0));
  for (int cycle = 1; cycle <= 60; ++cycle) {
    recorder_->on_frame(match_, frame(cycle, 8000.0));
  }
  recorder_->on_status(info(match::MatchStatus::Stopped, 40));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ((*queries_->summary(match_))["cycles"], 60);
}

TEST_F(MatchRecorderTest, AMatchThatFailsBeforeItsRobotsStartClosesTheirRows) {
  auto failed = info(match::MatchStatus::Failed, 0);
  failed.error = "the server ended before time_over";
  recorder_->on_status(failed);
  EXPECT_TRUE(writer_->flush());
  const auto robots = queries_->robots(match_);
  ASSERT_TRUE(robots);
  ASSERT_EQ((*robots)["items"].size(), 4U);
  for (const auto& item : (*robots)["items"]) {
    EXPECT_EQ(item["state"], "exited") << item.dump();
    EXPECT_TRUE(item["pid"].is_null());
  }
}

// A recorder whose task lookups read the store, as the manager's do.
std::shared_ptr<MatchRecorder> looking_up_tasks(std::int64_t match, store::TelemetryWriter& writer,
                                                net::EventHub& hub, store::Queries& queries) {
  return std::make_shared<MatchRecorder>(
      match, writer, hub,
      [&queries](std::int64_t id, int task) -> std::optional<json> {
        auto object = queries.task(id, task);
        return object ? std::optional<json>(std::move(*object)) : std::nullopt;
      },
      [](std::function<void()> job) { job(); });
}

int create_task(store::TelemetryWriter& writer, std::int64_t match) {
  store::NewTask task;
  task.side = "left";
  task.kind = "intercept";
  auto id = writer.call([&](store::Recorder& r) { return r.create_task(match, task); }).get();
  EXPECT_TRUE(id) << id.error().message;
  return id.value_or(0);
}

std::string task_state(int task, int cycle, const char* to, const char* reason) {
  return json{{"event", "task_state"}, {"cycle", cycle}, {"robot", 1}, {"team", "HAMR"},
              {"task", task}, {"from", "underway"}, {"to", to}, {"assignees", json::array()},
              {"reassigned", false}, {"reason", reason}}
      .dump();
}

// Issue 9: a finished match showed its tasks underway, an aborted one bidding.
TEST_F(MatchRecorderTest, TheEndOfTheMatchExpiresItsOpenTasksAndPublishesThemFirst) {
  const auto recorder = looking_up_tasks(match_, *writer_, hub_, *queries_);
  const int task = create_task(*writer_, match_);
  std::vector<std::string> seen;
  subscribe([&](const json& message) {
    const std::string type = message.value("type", "");
    if (type == "status") {
      seen.push_back("status " + message.value("status", ""));
    } else if (type == "task") {
      seen.push_back("task " + message["task"].value("status", "") + " " +
                     message["task"].value("end_reason", ""));
      EXPECT_EQ((*queries_->task(match_, task))["status"], message["task"]["status"]);
    }
  });
  recorder->on_status(info(match::MatchStatus::Running, 0));
  recorder->on_status(info(match::MatchStatus::Finished, 100));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(seen, (std::vector<std::string>{"status running", "task expired match finished",
                                            "status finished"}));
  const auto row = *queries_->task(match_, task);
  EXPECT_EQ(row["ended_cycle"], 100);
  EXPECT_EQ(row["events"].back()["reason"], "match finished");
}

TEST_F(MatchRecorderTest, ReportsAfterAFinalStatusPublishNoTaskChange) {
  const auto recorder = looking_up_tasks(match_, *writer_, hub_, *queries_);
  const int task = create_task(*writer_, match_);
  std::vector<std::string> statuses;
  subscribe([&](const json& message) {
    if (message.value("type", "") == "task") {
      statuses.push_back(message["task"].value("status", ""));
    }
  });
  recorder->on_status(info(match::MatchStatus::Running, 0));
  recorder->on_telemetry(match_, "left-1", task_state(task, 40, "completed", "completed by 1"));
  recorder->on_telemetry(match_, "left-2", task_state(task, 44, "bidding", "assignee 1 silent"));
  recorder->on_telemetry(match_, "left-2", task_state(task, 47, "awarded", "awarded"));
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ(statuses, std::vector<std::string>{"completed"});
  EXPECT_EQ((*queries_->task(match_, task))["status"], "completed");
}

// Unwatched, a task_state line (also one whose kind is spelt with a JSON
// escape) is still followed up: the task's final status is remembered, so a
// client that subscribes later is not sent a change that did not happen.
TEST_F(MatchRecorderTest, TaskStatesOfAnUnwatchedMatchCountTowardsWhatWasPublished) {
  const auto recorder = looking_up_tasks(match_, *writer_, hub_, *queries_);
  const int task = create_task(*writer_, match_);
  recorder->on_status(info(match::MatchStatus::Running, 0));
  auto escaped = task_state(task, 40, "completed", "completed by 1");
  const auto kind = escaped.find("task_state");
  ASSERT_NE(kind, std::string::npos);
  escaped.replace(kind, 10, "task\\u005fstate");
  recorder->on_telemetry(match_, "left-1", escaped);
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ((*queries_->task(match_, task))["status"], "completed");
  std::vector<std::string> statuses;
  subscribe([&](const json& message) {
    if (message.value("type", "") == "task") {
      statuses.push_back(message["task"].value("status", ""));
    }
  });
  recorder->on_telemetry(match_, "left-2", task_state(task, 44, "bidding", "assignee 1 silent"));
  EXPECT_TRUE(writer_->flush());
  EXPECT_TRUE(statuses.empty());
}

}  // namespace
}  // namespace hamr::server::app
