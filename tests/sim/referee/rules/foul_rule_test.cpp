#include "sim/referee/rules/foul_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

// r2 dribbles away from l2 (both facing +x), the ball in front of r2;
// fouls are always seen.
class FoulRuleTest : public testing::RefereeFixture {
 protected:
  void set_up_tackle_from_behind(double x) {
    for (auto& type : world_.player_types) type.foul_detect_probability = 1.0;
    tackler_ = &place(world_, Side::Left, 2, {x - 0.2, 0.0});
    victim_ = &place(world_, Side::Right, 2, {x, 0.0});
    world_.play_mode = PlayMode::PlayOn;
    world_.ball.pos = {x + 0.5, 0.0};
    sim_.dash(*victim_, 50.0);
  }

  world::Player* tackler_ = nullptr;
  world::Player* victim_ = nullptr;
};

TEST_F(FoulRuleTest, TackleFromBehindIsAFoul) {
  set_up_tackle_from_behind(0.0);
  sim_.tackle(*tackler_, 0.0, false);
  EXPECT_EQ(world_.play_mode, PlayMode::FoulChargeL);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"foul_charge_l"}));
  EXPECT_NEAR(world_.ball.pos.x(), -0.2, 1e-12);
  EXPECT_EQ(victim_->foul_charged_cycles, 0);
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
}

TEST_F(FoulRuleTest, IntentionalFoulFreezesTheVictimAndBooksTheTackler) {
  set_up_tackle_from_behind(0.0);
  sim_.tackle(*tackler_, 0.0, true);
  EXPECT_EQ(listener_.messages,
            (std::vector<std::string>{"foul_charge_l", "yellow_card_l_2"}));
  EXPECT_EQ(victim_->foul_charged_cycles, 5);
  EXPECT_EQ(tackler_->tackle_cycles, 0);
  EXPECT_EQ(tackler_->card, world::Card::Yellow);
}

TEST_F(FoulRuleTest, FoulInsideOwnPenaltyAreaGivesAnIndirectFreeKick) {
  set_up_tackle_from_behind(-45.0);
  sim_.tackle(*tackler_, 0.0, false);
  ASSERT_EQ(world_.play_mode, PlayMode::FoulChargeL);
  steps(31);
  EXPECT_EQ(world_.play_mode, PlayMode::IndirectFreeKickR);
}

TEST_F(FoulRuleTest, TackleFromTheFrontIsFair) {
  set_up_tackle_from_behind(0.0);
  victim_->body = 3.141592653589793;  // facing the tackler
  sim_.tackle(*tackler_, 0.0, false);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
