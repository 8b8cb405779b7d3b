#include "sim/referee/rules/out_of_bounds_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class OutOfBoundsRuleTest : public testing::RefereeFixture {
 protected:
  static constexpr double kHalfPi = 1.5707963267948966;
};

TEST_F(OutOfBoundsRuleTest, TouchLineGivesKickInToTheOtherSide) {
  world::Player& l = place(world_, Side::Left, 4, {10.0, -32.0}, -kHalfPi);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {10.0, -32.5};
  sim_.kick(l, 100.0, 0.0);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::KickInR);
  EXPECT_EQ(last_message(), "kick_in_r");
  EXPECT_NEAR(world_.ball.pos.x(), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(world_.ball.pos.y(), -34.0);
}

TEST_F(OutOfBoundsRuleTest, UntouchedBallOverTheTouchLineIsDropped) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-20.0, 33.95};
  world_.ball.vel = {0.0, 1.0};
  steps(1);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_DOUBLE_EQ(world_.ball.pos.y(), 34.0);
}

TEST_F(OutOfBoundsRuleTest, AttackerOverTheGoalLineGivesGoalKick) {
  world::Player& l = place(world_, Side::Left, 9, {50.0, 15.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {50.5, 15.0};
  sim_.kick(l, 100.0, 0.0);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalKickR);
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(47.0, 9.16));
}

TEST_F(OutOfBoundsRuleTest, DefenderOverTheGoalLineGivesCorner) {
  world::Player& r = place(world_, Side::Right, 2, {50.0, -15.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {50.5, -15.0};
  sim_.kick(r, 100.0, 0.0);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::CornerKickL);
  EXPECT_EQ(last_message(), "corner_kick_l");
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(51.5, -33.0));
}

}  // namespace
}  // namespace hamr::sim::referee::rules
