#include "sim/referee/rules/ball_stuck_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;

class BallStuckRuleTest : public testing::RefereeFixture {};

TEST_F(BallStuckRuleTest, BallStillForDropBallTimeIsDropped) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {5.0, 5.0};
  steps(100);
  EXPECT_FALSE(said("drop_ball"));
  steps(1);
  EXPECT_TRUE(said("drop_ball"));
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

TEST_F(BallStuckRuleTest, MovingBallRestartsTheCount) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {5.0, 5.0};
  steps(80);
  world_.ball.pos = {15.0, 5.0};
  steps(80);
  EXPECT_FALSE(said("drop_ball"));
}

}  // namespace
}  // namespace hamr::sim::referee::rules
