#include "server/api/task_request.hpp"

#include <gtest/gtest.h>

#include "tests/server/api/error_details.hpp"

namespace hamr::server::api {
namespace {

using nlohmann::json;

TEST(TaskRequestTest, MarkTaskBecomesTheAgentsInjectLine) {
  auto task = parse_task_request(
      json::parse(R"({"side":"left","kind":"mark","params":{"unum":9},"priority":2,
                      "deadline_cycles":300})"));
  ASSERT_TRUE(task) << task.error().message;
  EXPECT_EQ(task->side, rcss::Side::Left);
  EXPECT_FALSE(task->robot);
  EXPECT_EQ(task->inject_line(3),
            R"({"deadline_cycles":300,"id":3,"kind":"mark","params":{"unum":9},"priority":2,)"
            R"("robots_needed":1,"type":"inject_task"})");
  EXPECT_EQ(cancel_line(3), R"({"id":3,"type":"cancel_task"})");
}

TEST(TaskRequestTest, SideComesFromTheNamedRobot) {
  auto task = parse_task_request(
      json::parse(R"({"kind":"goto","params":{"x":-10.5,"y":3},"robot":"right-4"})"));
  ASSERT_TRUE(task) << task.error().message;
  EXPECT_EQ(task->side, rcss::Side::Right);
  ASSERT_TRUE(task->robot);
  EXPECT_EQ(task->robot->str(), "right-4");
  EXPECT_EQ(task->params.dump(), R"({"x":-10.5,"y":3.0})");
  auto clash = parse_task_request(json::parse(R"({"side":"left","kind":"intercept","robot":"right-4"})"));
  ASSERT_FALSE(clash);
  EXPECT_EQ(fields(clash.error()), std::vector<std::string>{"robot"});
}

TEST(TaskRequestTest, ParamsAsTheKindNeedsThem) {
  auto guard = parse_task_request(
      json::parse(R"({"side":"left","kind":"guard","params":{"x":1,"radius":0,"extra":1}})"));
  ASSERT_FALSE(guard);
  EXPECT_EQ(fields(guard.error()),
            (std::vector<std::string>{"params.extra", "params.y", "params.radius"}));
  auto mark = parse_task_request(json::parse(R"({"side":"left","kind":"mark","params":{"unum":12}})"));
  ASSERT_FALSE(mark);
  EXPECT_EQ(fields(mark.error()), std::vector<std::string>{"params.unum"});
  auto play = parse_task_request(json::parse(R"({"side":"left","kind":"play","params":{"name":"DRIVE"}})"));
  EXPECT_TRUE(play) << play.error().message;
  auto formation =
      parse_task_request(json::parse(R"({"side":"left","kind":"formation","params":{"name":"9-0-1"}})"));
  ASSERT_FALSE(formation);
  EXPECT_EQ(fields(formation.error()), std::vector<std::string>{"params.name"});
}

TEST(TaskRequestTest, CollectsEveryTopLevelError) {
  auto task = parse_task_request(
      json::parse(R"({"side":"middle","kind":"dance","priority":1.5,"deadline_cycles":-1,
                      "robots_needed":0,"robot":"left-12","when":"now"})"));
  ASSERT_FALSE(task);
  EXPECT_EQ(fields(task.error()),
            (std::vector<std::string>{"when", "side", "robot", "kind", "priority",
                                      "deadline_cycles", "robots_needed"}));
  auto empty = parse_task_request(json::object());
  ASSERT_FALSE(empty);
  EXPECT_EQ(fields(empty.error()), (std::vector<std::string>{"side", "kind"}));
}

}  // namespace
}  // namespace hamr::server::api
