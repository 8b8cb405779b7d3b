#include "cli/render/robot_views.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

const char* const kRobots = R"({"items":[
  {"id":"left-1","side":"left","unum":1,"team":"HAMR","goalie":true,"state":"running","pid":1234,
   "restarts":0,"killed_by_request":false,"exit":null,"last_cycle":812,"task":null,"stamina":7800.0,
   "position":{"x":-49.5,"y":0.0}},
  {"id":"left-7","side":"left","unum":7,"team":"HAMR","goalie":false,"state":"killed","pid":null,
   "restarts":1,"killed_by_request":true,"exit":{"code":null,"signal":9,"cycle":812},
   "last_cycle":812,"task":3,"stamina":null},
  {"id":"right-2","side":"right","unum":2,"team":"Reactive","goalie":false,"state":"exited",
   "pid":null,"restarts":0,"killed_by_request":false,"exit":{"code":0,"signal":null,"cycle":6000},
   "last_cycle":6000,"task":null,"stamina":4120.5},
  {"id":"right-4","side":"right","unum":4,"team":"HELIOS","goalie":false,"state":"running",
   "pid":4321,"restarts":0,"killed_by_request":false,"exit":null,"last_cycle":812,"task":null,
   "stamina":7012.0,"position":{"x":12.26,"y":-3.04}}]})";

// Every robot's position and stamina are the last frame's: a hamr-agent
// robot's and an external team's alike (right-4, a HELIOS player known from
// frames only); without a position (over, killed) "-".
TEST(RobotViewsTest, List) {
  EXPECT_EQ(
      robot_list(json::parse(kRobots)),
      "ROBOT    TEAM      ROLE    STATE                 PID  RESTARTS  LAST CYCLE  TASK    "
      "POSITION  STAMINA  EXIT\n"
      "left-1   HAMR      goalie  running              1234         0         812     -  "
      "-49.5, 0.0   7800.0  -\n"
      "left-7   HAMR      player  killed (by request)     -         1         812     3           "
      "-        -  signal 9 at cycle 812\n"
      "right-2  Reactive  player  exited                  -         0        6000     -           "
      "-   4120.5  code 0 at cycle 6000\n"
      "right-4  HELIOS    player  running              4321         0         812     -  "
      "12.3, -3.0   7012.0  -\n");
}

TEST(RobotViewsTest, Position) {
  EXPECT_EQ(robot_position(json::parse(R"({"position":{"x":-0.04,"y":33.96}})")), "0.0, 34.0");
  EXPECT_EQ(robot_position(json::parse(R"({"position":{"x":-52.46,"y":-0.06}})")), "-52.5, -0.1");
  EXPECT_EQ(robot_position(json::parse(R"({"position":null})")), "-");
  EXPECT_EQ(robot_position(json::parse(R"({"position":{"x":1.0}})")), "-");
  EXPECT_EQ(robot_position(json::parse(R"({"position":{"x":"1","y":2}})")), "-");
  EXPECT_EQ(robot_position(json::object()), "-");
  EXPECT_EQ(robot_position(json()), "-");
}

TEST(RobotViewsTest, EmptyList) {
  EXPECT_EQ(robot_list(json{{"items", json::array()}}), "no robots\n");
}

TEST(RobotViewsTest, Actions) {
  const auto robots = json::parse(kRobots)["items"];
  EXPECT_EQ(robot_action(robots[1], "kill"), "left-7: kill requested (state killed, pid -)\n");
  EXPECT_EQ(robot_action(robots[0], "restart"),
            "left-1: restart requested (state running, pid 1234)\n");
}

TEST(RobotViewsTest, Exit) {
  EXPECT_EQ(robot_exit(json()), "-");
  EXPECT_EQ(robot_exit(json{{"code", 3}, {"signal", nullptr}, {"cycle", nullptr}}), "code 3");
  EXPECT_EQ(robot_exit(json{{"code", nullptr}, {"signal", 15}, {"cycle", 40}}),
            "signal 15 at cycle 40");
}

TEST(RobotViewsTest, APendingRestartIsShownWithItsReason) {
  const auto robot = json::parse(R"({"id":"left-7","team":"HAMR","goalie":false,"state":"killed",
    "pid":null,"restarts":1,"killed_by_request":true,"exit":{"code":null,"signal":9,"cycle":90},
    "last_cycle":90,"task":null,"stamina":null,
    "restart_pending":"the server refuses a reconnect during play_on"})");
  EXPECT_EQ(robot_list(json{{"items", json::array({robot})}}),
            "ROBOT   TEAM  ROLE    STATE                                 PID  RESTARTS  LAST CYCLE  "
            "TASK  POSITION  STAMINA  EXIT\n"
            "left-7  HAMR  player  killed (by request), restart pending    -         1          90     "
            "-         -        -  signal 9 at cycle 90\n"
            "left-7: restart pending: the server refuses a reconnect during play_on\n");
  EXPECT_EQ(robot_action(robot, "restart"),
            "left-7: restart requested (state killed, pid -)\n"
            "left-7: restart pending: the server refuses a reconnect during play_on\n");
}

}  // namespace
}  // namespace hamr::cli::render
