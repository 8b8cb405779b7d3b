#include "sim/referee/rules/time_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class TimeRuleTest : public testing::RefereeFixture {};

TEST_F(TimeRuleTest, HalfTimeAfterThreeThousandCycles) {
  world::Player& l = place(world_, Side::Left, 7, {20.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 2999;
  world_.ball.pos = {10.0, 10.0};
  steps(1);
  EXPECT_EQ(world_.time, 3000);
  EXPECT_EQ(world_.half, 2);
  EXPECT_EQ(world_.play_mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"half_time", "before_kick_off"}));
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d::Zero());
  EXPECT_LT(l.pos.x(), 0.0);
  sim_.kick_off();
  EXPECT_EQ(world_.play_mode, PlayMode::KickOffR);
}

TEST_F(TimeRuleTest, TimeUpWhenTheScoresDiffer) {
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 5999;
  world_.half = 2;
  world_.team(Side::Right).score = 1;
  steps(1);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"time_up", "time_over"}));
  EXPECT_EQ(world_.play_mode, PlayMode::TimeOver);
  steps(3);
  EXPECT_EQ(world_.time, 6000);
}

TEST_F(TimeRuleTest, TiedGameGoesIntoExtraTimeWithFreshCapacity) {
  world::Player& l = place(world_, Side::Left, 7, {-20.0, 0.0});
  l.capacity = 10.0;
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 5999;
  world_.half = 2;
  steps(1);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"time_extended", "before_kick_off"}));
  EXPECT_EQ(world_.half, 3);
  EXPECT_EQ(world_.time, 6000);
  EXPECT_GT(l.capacity, 130000.0);
  sim_.kick_off();
  EXPECT_EQ(world_.play_mode, PlayMode::KickOffL);
}

TEST_F(TimeRuleTest, MissingTeamEndsTheMatch) {
  world_.team(Side::Right).name.clear();
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 5999;
  world_.half = 2;
  steps(1);
  EXPECT_EQ(listener_.messages.front(), "time_up_without_a_team");
  EXPECT_EQ(world_.play_mode, PlayMode::TimeOver);
}

TEST_F(TimeRuleTest, EndOfExtraTimeIsTimeUp) {
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 7999;
  world_.half = 4;
  world_.team(Side::Left).score = 2;
  world_.team(Side::Right).score = 1;
  steps(1);
  EXPECT_EQ(listener_.messages.front(), "time_up");
}

TEST_F(TimeRuleTest, TieWithoutShootOutIsTimeUp) {
  world_.params.penalty_shoot_outs = false;
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 7999;
  world_.half = 4;
  steps(1);
  EXPECT_EQ(listener_.messages.front(), "time_up");
  EXPECT_EQ(world_.play_mode, PlayMode::TimeOver);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
