#include "sim/referee/rules/goal_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class GoalRuleTest : public testing::RefereeFixture {};

TEST_F(GoalRuleTest, BallOverTheLineBetweenThePostsScores) {
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 200;
  world_.ball.pos = {52.3, 2.0};
  world_.ball.vel = {0.5, 0.0};
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalL);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"goal_l_1"}));
  EXPECT_EQ(world_.team(Side::Left).score, 1);
  EXPECT_EQ(world_.ball.vel, Eigen::Vector2d::Zero());
  const int goal_time = world_.time;
  steps(50);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalL);
  EXPECT_EQ(world_.time, goal_time);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::KickOffR);
  EXPECT_EQ(last_message(), "kick_off_r");
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d::Zero());
  EXPECT_EQ(world_.time, goal_time + 1);
}

TEST_F(GoalRuleTest, PlayersAreSentBackToTheirHalvesForTheKickOff) {
  world::Player& l = place(world_, Side::Left, 9, {30.0, 3.0});
  world_.play_mode = PlayMode::GoalL;
  steps(51);
  EXPECT_EQ(world_.play_mode, PlayMode::KickOffR);
  EXPECT_LE(l.pos.x(), 0.0);
}

TEST_F(GoalRuleTest, OwnGoalCountsForTheOtherSide) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-52.4, -6.0};
  world_.ball.vel = {-0.5, 0.0};
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalR);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"goal_r_1"}));
}

TEST_F(GoalRuleTest, NoGoalStraightFromAnIndirectFreeKick) {
  world::Player& l = place(world_, Side::Left, 9, {51.0, 0.0});
  sim_.change_play_mode(PlayMode::IndirectFreeKickL);
  world_.ball.pos = {51.5, 0.0};
  sim_.kick(l, 100.0, 0.0);
  steps(1);
  EXPECT_FALSE(said("goal_l_1"));
  EXPECT_EQ(world_.play_mode, PlayMode::GoalKickR);
}

TEST_F(GoalRuleTest, GoldenGoalInExtraTimeEndsTheMatch) {
  world_.params.golden_goal = true;
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 6100;
  world_.half = 3;
  world_.ball.pos = {52.3, 2.0};
  world_.ball.vel = {0.5, 0.0};
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::TimeOver);
  EXPECT_TRUE(said("goal_l_1"));
}

}  // namespace
}  // namespace hamr::sim::referee::rules
