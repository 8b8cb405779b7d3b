#include "agent/telemetry/control_message.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace hamr::agent::telemetry {
namespace {

using coordinator::TaskKind;

TEST(ControlMessageTest, ReadsAMarkTaskWithAllFields) {
  auto parsed = parse_control(
      R"({"type":"inject_task","id":3,"kind":"mark","params":{"unum":9},"priority":2,)"
      R"("deadline_cycles":300,"robots_needed":1})");
  ASSERT_TRUE(parsed) << parsed.error().message;
  const auto& task = std::get<InjectTask>(*parsed).task;
  EXPECT_EQ(task.id, 3);
  EXPECT_EQ(task.kind, TaskKind::Mark);
  EXPECT_EQ(task.params.unum, 9);
  EXPECT_EQ(task.priority, 2);
  EXPECT_EQ(task.deadline_cycles, 300);
  EXPECT_EQ(task.robots_needed, 1);
}

TEST(ControlMessageTest, DefaultsPriorityDeadlineAndRobotsNeeded) {
  auto parsed = parse_control(
      R"({"type":"inject_task","id":0,"kind":"guard","params":{"x":-30.5,"y":4,"radius":5}})");
  ASSERT_TRUE(parsed) << parsed.error().message;
  const auto& task = std::get<InjectTask>(*parsed).task;
  EXPECT_EQ(task.kind, TaskKind::Guard);
  EXPECT_EQ(task.params.point, Eigen::Vector2d(-30.5, 4.0));
  EXPECT_EQ(task.params.radius, 5.0);
  EXPECT_EQ(task.priority, 0);
  EXPECT_EQ(task.deadline_cycles, 0);
  EXPECT_EQ(task.robots_needed, 1);
}

TEST(ControlMessageTest, ReadsEveryOtherType) {
  EXPECT_EQ(parse_control(R"({"type":"cancel_task","id":42})"), ControlMessage(CancelTask{42}));
  EXPECT_EQ(parse_control(R"({"type":"set_goal","kind":"formation","name":"4-3-3"})"),
            ControlMessage(SetGoal{SetGoal::Kind::Formation, "4-3-3"}));
  EXPECT_EQ(parse_control(R"({"type":"set_goal","kind":"play","name":"scoring"})"),
            ControlMessage(SetGoal{SetGoal::Kind::Play, "scoring"}));
  EXPECT_EQ(parse_control(R"({"type":"set_comm","layers":["deliberator","coordinator"]})"),
            ControlMessage(SetComm{{"coordinator", "deliberator"}}));
  EXPECT_EQ(parse_control(R"({"type":"set_comm","layers":[]})"), ControlMessage(SetComm{}));
  EXPECT_EQ(parse_control(R"({"type":"shutdown"})"), ControlMessage(Shutdown{}));
  EXPECT_EQ(parse_control(R"({"type":"inject_task","id":5,"kind":"intercept"})"),
            ControlMessage(InjectTask{{5, TaskKind::Intercept, {}, 0, 0, 1}}));
}

TEST(ControlMessageTest, RefusesBadInputWithAStableCode) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "control.bad_json"},
      {"{\"type\":", "control.bad_json"},
      {"garbage \x01\xff", "control.bad_json"},
      {"[1,2]", "control.not_an_object"},
      {"42", "control.not_an_object"},
      {"{}", "control.missing_field"},
      {R"({"type":7})", "control.bad_field"},
      {R"({"type":"explode"})", "control.unknown_type"},
      {R"({"type":"inject_task","kind":"mark","params":{"unum":9}})", "control.missing_field"},
      {R"({"type":"inject_task","id":100,"kind":"mark","params":{"unum":9}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":-1,"kind":"goto","params":{"x":0,"y":0}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1.5,"kind":"intercept"})", "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"dance"})", "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"mark"})", "control.missing_field"},
      {R"({"type":"inject_task","id":1,"kind":"mark","params":{"unum":12}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"pass_to","params":{"unum":"7"}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"goto","params":{"x":1}})",
       "control.missing_field"},
      {R"({"type":"inject_task","id":1,"kind":"goto","params":{"x":"a","y":1}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"guard","params":{"x":1,"y":1,"radius":0}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"goto","params":[1,2]})", "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"formation","params":{"name":""}})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"intercept","robots_needed":0})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"intercept","robots_needed":12})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"intercept","deadline_cycles":-5})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"intercept","priority":"high"})",
       "control.bad_field"},
      {R"({"type":"inject_task","id":1,"kind":"intercept","priority":1e300})",
       "control.bad_field"},
      {R"({"type":"cancel_task"})", "control.missing_field"},
      {R"({"type":"set_goal","kind":"mood","name":"x"})", "control.bad_field"},
      {R"({"type":"set_goal","kind":"play"})", "control.missing_field"},
      {R"({"type":"set_comm","layers":"coordinator"})", "control.bad_field"},
      {R"({"type":"set_comm","layers":["coordinator","kernel"]})", "control.bad_field"},
      {R"({"type":"set_comm"})", "control.missing_field"},
  };
  for (const auto& [line, code] : cases) {
    auto parsed = parse_control(line);
    ASSERT_FALSE(parsed) << line;
    EXPECT_EQ(parsed.error().code, code) << line << ": " << parsed.error().message;
    EXPECT_FALSE(parsed.error().message.empty());
  }
}

TEST(ControlMessageTest, ErrorMessagesNameTheField) {
  auto parsed = parse_control(R"({"type":"inject_task","id":1,"kind":"goto","params":{"x":1}})");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message, R"(missing field "params.y")");
  parsed = parse_control(R"({"type":"inject_task","id":100,"kind":"intercept"})");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message, R"(field "id": must be in 0..99)");
}

}  // namespace
}  // namespace hamr::agent::telemetry
