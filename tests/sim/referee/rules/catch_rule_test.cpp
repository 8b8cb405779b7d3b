#include "sim/referee/rules/catch_rule.hpp"

#include <gtest/gtest.h>

#include "sim/referee/pitch_areas.hpp"
#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class CatchRuleTest : public testing::RefereeFixture {};

TEST_F(CatchRuleTest, CatchInsideTheAreaGivesTheGoalieAFreeKick) {
  world::Player& g = place(world_, Side::Right, 1, {48.0, 0.0}, 3.141592653589793, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {47.0, 0.0};
  sim_.catch_ball(g, 0.0);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"goalie_catch_ball_r", "free_kick_r"}));
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
}

TEST_F(CatchRuleTest, CatchOutsideThePenaltyAreaIsAFault) {
  world::Player& g = place(world_, Side::Left, 1, {-30.0, 0.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-29.0, 0.0};
  sim_.catch_ball(g, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::CatchFaultL);
  EXPECT_EQ(last_message(), "catch_fault_l");
  EXPECT_FALSE(world_.ball_holder.has_value());
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
  EXPECT_EQ(last_message(), "free_kick_r");
}

TEST_F(CatchRuleTest, CarryingTheBallOutOfTheAreaIsAFault) {
  world::Player& g = place(world_, Side::Left, 1, {-50.0, 0.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-49.0, 0.0};
  sim_.catch_ball(g, 0.0);
  ASSERT_EQ(world_.play_mode, PlayMode::FreeKickL);
  steps(1);
  sim_.move(g, -30.0, 0.0);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::CatchFaultL);
  // The ball is placed out of the left penalty area for the right side's kick.
  EXPECT_FALSE(referee::pitch_areas::in_penalty_area(Side::Left, world_.ball.pos));
}

TEST_F(CatchRuleTest, GoalieKickEndsTheFreeKick) {
  world::Player& g = place(world_, Side::Left, 1, {-50.0, 0.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-49.0, 0.0};
  sim_.catch_ball(g, 0.0);
  steps(1);
  sim_.kick(g, 100.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_FALSE(world_.ball_holder.has_value());
}

}  // namespace
}  // namespace hamr::sim::referee::rules
