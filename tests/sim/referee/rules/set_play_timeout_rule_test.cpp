#include "sim/referee/rules/set_play_timeout_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;

class SetPlayTimeoutRuleTest : public testing::RefereeFixture {};

TEST_F(SetPlayTimeoutRuleTest, SetPlayNotTakenBecomesADropBall) {
  sim_.referee().award_kick_in(rcss::Side::Left, {10.0, 34.0});
  steps(99);
  EXPECT_EQ(world_.play_mode, PlayMode::KickInL);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  const std::vector<std::string> tail(listener_.messages.end() - 2, listener_.messages.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"drop_ball", "play_on"}));
}

}  // namespace
}  // namespace hamr::sim::referee::rules
