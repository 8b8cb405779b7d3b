#include "sim/referee/rules/kick_off_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class KickOffRuleTest : public testing::RefereeFixture {};

TEST_F(KickOffRuleTest, BeforeKickOffPlayersReturnToTheirHalf) {
  world::Player& l = place(world_, Side::Left, 4, {10.0, 5.0});
  world::Player& r = place(world_, Side::Right, 4, {-10.0, 5.0});
  steps(1);
  EXPECT_LE(l.pos.x(), 0.0);
  EXPECT_GE(r.pos.x(), 0.0);
}

TEST_F(KickOffRuleTest, BeforeTheFirstKickOffOnlyTheRightTeamLeavesTheCircle) {
  world::Player& l = place(world_, Side::Left, 9, {-0.5, 0.0});
  world::Player& r = place(world_, Side::Right, 9, {1.0, 0.0});
  steps(1);
  EXPECT_EQ(l.pos, Eigen::Vector2d(-0.5, 0.0));
  EXPECT_NEAR(r.pos.norm(), 9.15 + 0.3, 1e-9);
}

TEST_F(KickOffRuleTest, AtKickOffAttackersStopOnTheLineAndDefendersLeaveTheCircle) {
  world::Player& l = place(world_, Side::Left, 4, {-5.0, 5.0});
  world::Player& r = place(world_, Side::Right, 4, {3.0, 0.0});
  sim_.kick_off();
  l.pos = {2.0, 5.0};
  steps(1);
  EXPECT_DOUBLE_EQ(l.pos.x(), -0.3);
  EXPECT_DOUBLE_EQ(l.pos.y(), 5.0);
  EXPECT_NEAR(r.pos.norm(), 9.15 + 0.3, 1e-4);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
