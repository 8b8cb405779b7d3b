#include "sim/referee/rules/free_kick_fault_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class FreeKickFaultRuleTest : public testing::RefereeFixture {
 protected:
  // l4 takes a free kick at (10, 10), then dashes.
  void take_and_dash() {
    taker_ = &place(world_, Side::Left, 4, {9.5, 10.0});
    sim_.referee().award_free_kick(Side::Left, {10.0, 10.0});
    sim_.kick(*taker_, 20.0, 0.0);
    steps(1);
    sim_.dash(*taker_, 30.0);
    steps(1);
    world_.ball.pos = taker_->pos + Eigen::Vector2d(0.5, 0.0);
    world_.ball.vel.setZero();
  }

  world::Player* taker_ = nullptr;
};

TEST_F(FreeKickFaultRuleTest, TakerPlayingTheBallAgainAfterDashingIsAFault) {
  take_and_dash();
  sim_.kick(*taker_, 20.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickFaultL);
  EXPECT_EQ(last_message(), "free_kick_fault_l");
  EXPECT_NE(taker_->state & world::state_bits::kFreeKickFault, 0U);
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
}

TEST_F(FreeKickFaultRuleTest, AnotherPlayersTouchClearsTheTaker) {
  take_and_dash();
  world::Player& mate = place(world_, Side::Left, 5, world_.ball.pos + Eigen::Vector2d(0.5, 0.0),
                              3.141592653589793);
  sim_.kick(mate, 5.0, 0.0);
  steps(1);
  world_.ball.pos = taker_->pos + Eigen::Vector2d(0.5, 0.0);
  sim_.kick(*taker_, 20.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
