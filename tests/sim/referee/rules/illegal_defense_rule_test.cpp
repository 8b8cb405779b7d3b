#include "sim/referee/rules/illegal_defense_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class IllegalDefenseRuleTest : public testing::RefereeFixture {
 protected:
  // Right attacker r9 kicks in the left half while four left defenders
  // stand in front of their goal.
  void crowd_the_box() {
    world_.params.illegal_defense_number = 4;
    for (int unum = 2; unum <= 5; ++unum) {
      place(world_, Side::Left, unum, {-45.0, -6.0 + 3.0 * unum});
    }
    attacker_ = &place(world_, Side::Right, 9, {-20.0, 30.0}, 3.141592653589793);
    world_.play_mode = PlayMode::PlayOn;
    world_.ball.pos = {-20.5, 30.0};
    sim_.kick(*attacker_, 5.0, 0.0);
  }

  world::Player* attacker_ = nullptr;
};

TEST_F(IllegalDefenseRuleTest, CrowdedBoxForTwentyCyclesIsIllegal) {
  crowd_the_box();
  steps(19);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_NE(world_.player(Side::Left, 2).state & world::state_bits::kIllegalDefense, 0U);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::IllegalDefenseL);
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(-41.5, 0.0));
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
}

TEST_F(IllegalDefenseRuleTest, OffByDefault) {
  crowd_the_box();
  world_.params.illegal_defense_number = 0;
  steps(40);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
