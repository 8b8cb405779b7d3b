#include "sim/referee/rules/set_play_clearance_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class SetPlayClearanceRuleTest : public testing::RefereeFixture {};

TEST_F(SetPlayClearanceRuleTest, OpponentsKeepNineFifteenFromAFreeKick) {
  world::Player& r = place(world_, Side::Right, 4, {13.0, 10.0});
  world::Player& l = place(world_, Side::Left, 4, {11.0, 10.0});
  sim_.referee().award_free_kick(Side::Left, {12.0, 10.0});
  EXPECT_NEAR((r.pos - world_.ball.pos).norm(), 9.15 + 0.3 + 1e-5, 1e-9);
  EXPECT_EQ(l.pos, Eigen::Vector2d(11.0, 10.0));
  // Still kept away while the kick is not taken.
  r.pos = {12.5, 10.0};
  steps(1);
  EXPECT_GT((r.pos - world_.ball.pos).norm(), 9.15);
}

TEST_F(SetPlayClearanceRuleTest, GoalKickPushesOpponentsOutOfThePenaltyArea) {
  world::Player& r = place(world_, Side::Right, 9, {-40.0, 5.0});
  sim_.referee().award_goal_kick(Side::Left, {-53.0, 2.0});
  steps(1);
  EXPECT_GT(r.pos.x(), -36.0);
}

TEST_F(SetPlayClearanceRuleTest, OpponentTouchDuringGoalKickRetakesIt) {
  world::Player& g = place(world_, Side::Left, 1, {-47.5, 9.16}, 0.0, true);
  sim_.referee().award_goal_kick(Side::Left, {-53.0, 2.0});
  sim_.kick(g, 20.0, 0.0);
  steps(1);
  world::Player& r = place(world_, Side::Right, 9, {world_.ball.pos.x() + 0.5, 9.16},
                           3.141592653589793);
  sim_.kick(r, 20.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalKickL);
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(-47.0, 9.16));
}

}  // namespace
}  // namespace hamr::sim::referee::rules
