#include "sim/referee/rules/back_pass_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

constexpr double kPi = 3.141592653589793;

class BackPassRuleTest : public testing::RefereeFixture {
 protected:
  // l2 at (-40, 0) passes back towards its goalie at (-50, 0).
  void pass_back() {
    goalie_ = &place(world_, Side::Left, 1, {-50.0, 0.0}, 0.0, true);
    passer_ = &place(world_, Side::Left, 2, {-40.0, 0.0}, kPi);
    world_.play_mode = PlayMode::PlayOn;
    world_.ball.pos = {-40.5, 0.0};
    sim_.kick(*passer_, 30.0, 0.0);
    steps(1);
    world_.ball.pos = {-49.0, 0.0};
  }

  world::Player* goalie_ = nullptr;
  world::Player* passer_ = nullptr;
};

TEST_F(BackPassRuleTest, CatchingATeammatesPassIsABackPass) {
  pass_back();
  sim_.catch_ball(*goalie_, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::BackPassL);
  EXPECT_EQ(last_message(), "back_pass_l");
  EXPECT_NE(passer_->state & world::state_bits::kBackPass, 0U);
  // The ball is moved out of the goal area.
  EXPECT_NEAR(world_.ball.pos.x(), -47.0, 1e-9);
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::IndirectFreeKickR);
}

TEST_F(BackPassRuleTest, AnOpponentTouchInBetweenAllowsTheCatch) {
  pass_back();
  world::Player& r = place(world_, Side::Right, 9, {-45.0, 0.0});
  world_.ball.pos = {-44.5, 0.0};
  sim_.kick(r, 10.0, 180.0);
  steps(1);
  world_.ball.pos = {-49.0, 0.0};
  world_.ball.vel.setZero();
  sim_.catch_ball(*goalie_, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickL);
}

TEST_F(BackPassRuleTest, BackPassesCanBeSwitchedOff) {
  world_.params.back_passes = false;
  pass_back();
  sim_.catch_ball(*goalie_, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickL);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
