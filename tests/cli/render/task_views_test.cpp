#include "cli/render/task_views.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

json mark_task() {
  return json::parse(R"({"id":3,"match":1,"side":"left","kind":"mark","params":{"unum":9},
    "priority":0,"deadline_cycles":0,"robots_needed":1,"robot":null,"status":"awarded",
    "assignees":[6],"created_cycle":120,"awarded_cycle":131,"ended_cycle":null,"reassignments":0,
    "events":[
      {"cycle":120,"robot":"left-4","from":null,"to":"bidding","assignees":[],"reassigned":false,
       "reason":""},
      {"cycle":131,"robot":"left-4","from":"bidding","to":"awarded","assignees":[6],
       "reassigned":false,"reason":""}]})");
}

json guard_task() {
  json task = mark_task();
  task["id"] = 4;
  task["kind"] = "guard";
  task["params"] = {{"x", -30.5}, {"y", 4.0}, {"radius", 6.0}};
  task["status"] = "queued";
  task["assignees"] = json::array();
  task["awarded_cycle"] = nullptr;
  task["robot"] = "left-4";
  task["deadline_cycles"] = 300;
  task["events"] = json::array();
  return task;
}

TEST(TaskViewsTest, CreatedAndCancelling) {
  EXPECT_EQ(task_created(mark_task()), "task 3 awarded: mark unum=9 for left\n");
  EXPECT_EQ(task_created(guard_task()),
            "task 4 queued: guard radius=6.0 x=-30.5 y=4.0 for left (through left-4)\n");
  EXPECT_EQ(task_cancelling(mark_task()), "task 3: cancel sent (status awarded)\n");
}

TEST(TaskViewsTest, List) {
  EXPECT_EQ(
      task_list(json{
          {"items", {mark_task(), guard_task()}}, {"total", 2}, {"limit", 100}, {"offset", 0}}),
      "ID  SIDE  TASK                            PRIORITY  STATUS   ASSIGNEES  CREATED  "
      "AWARDED  ENDED  REASSIGNED\n"
      " 3  left  mark unum=9                            0  awarded  6              120      "
      "131      -           0\n"
      " 4  left  guard radius=6.0 x=-30.5 y=4.0         0  queued   -              120        "
      "-      -           0\n");
  EXPECT_EQ(task_list(json{{"items", json::array()}, {"total", 0}}), "no tasks\n");
}

TEST(TaskViewsTest, DetailsWithEvents) {
  EXPECT_EQ(task_details(mark_task()),
            "task        3  awarded\n"
            "match       1\n"
            "side        left\n"
            "what        mark unum=9\n"
            "priority    0\n"
            "deadline    none\n"
            "robots      1 needed, handed to every live robot\n"
            "assignees   6\n"
            "cycles      created 120, awarded 131, ended -\n"
            "reassigned  0 times\n"
            "\n"
            "events\n"
            "CYCLE  ROBOT   FROM     TO       ASSIGNEES  REASSIGNED  REASON\n"
            "  120  left-4  -        bidding  -          no          -\n"
            "  131  left-4  bidding  awarded  6          no          -\n");
}

TEST(TaskViewsTest, DetailsWithoutEvents) {
  const auto text = task_details(guard_task());
  EXPECT_NE(text.find("deadline    300 cycles\n"), std::string::npos) << text;
  EXPECT_NE(text.find("robots      1 needed, handed to left-4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("events\n  none yet\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace hamr::cli::render
