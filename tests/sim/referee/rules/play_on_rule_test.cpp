#include "sim/referee/rules/play_on_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class PlayOnRuleTest : public testing::RefereeFixture {};

TEST_F(PlayOnRuleTest, KickOffKickStartsPlay) {
  world::Player& l = place(world_, Side::Left, 9, {-0.4, 0.0});
  sim_.kick_off();
  sim_.kick(l, 50.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"kick_off_l", "play_on"}));
}

TEST_F(PlayOnRuleTest, MovingBallEndsASetPlay) {
  sim_.change_play_mode(PlayMode::KickInR);
  world_.ball.vel = {0.1, 0.0};
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

TEST_F(PlayOnRuleTest, GoalKickEndsWhenTheBallLeavesThePenaltyArea) {
  world::Player& g = place(world_, Side::Left, 1, {-47.5, 9.16}, 0.0, true);
  sim_.referee().award_goal_kick(Side::Left, {-53.0, 20.0});
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(-47.0, 9.16));
  sim_.kick(g, 100.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalKickL);
  steps(3);
  EXPECT_EQ(world_.play_mode, PlayMode::GoalKickL);
  steps(3);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
