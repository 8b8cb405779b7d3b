#include "sim/referee/rules/offside_rule.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class OffsideRuleTest : public testing::RefereeFixture {
 protected:
  // Passer l2 at the ball (9, 0); right goalie at 50 and defender at 20.
  void set_up_pass(double receiver_x) {
    passer_ = &place(world_, Side::Left, 2, {8.6, 0.0});
    receiver_ = &place(world_, Side::Left, 3, {receiver_x, 0.0});
    place(world_, Side::Right, 1, {50.0, 0.0}, 0.0, true);
    place(world_, Side::Right, 2, {20.0, 10.0});
    world_.play_mode = PlayMode::PlayOn;
    world_.ball.pos = {9.0, 0.0};
    sim_.kick(*passer_, 100.0, 0.0);
    steps(1);
    // The pass arrives: the receiver plays the ball.
    world_.ball.pos = {receiver_->pos.x() - 0.5, 0.0};
    world_.ball.vel.setZero();
    sim_.kick(*receiver_, 50.0, 0.0);
  }

  world::Player* passer_ = nullptr;
  world::Player* receiver_ = nullptr;
};

TEST_F(OffsideRuleTest, ReceiverBeyondTheSecondLastDefenderIsOffside) {
  set_up_pass(30.0);
  EXPECT_EQ(world_.play_mode, PlayMode::OffsideL);
  EXPECT_EQ(last_message(), "offside_l");
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(20.0, 0.0));
  const int time = world_.time;
  steps(30);
  EXPECT_EQ(world_.play_mode, PlayMode::OffsideL);
  // Offenders are kept behind the free-kick point.
  EXPECT_LE(receiver_->pos.x(), 20.0 - 9.15 + 1e-9);
  steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickR);
  EXPECT_EQ(last_message(), "free_kick_r");
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d(20.0, 0.0));
  EXPECT_EQ(world_.time, time + 1);
}

TEST_F(OffsideRuleTest, ReceiverBehindTheLineIsNotOffside) {
  set_up_pass(15.0);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_FALSE(said("offside_l"));
}

TEST_F(OffsideRuleTest, NoOffsideFromAKickIn) {
  passer_ = &place(world_, Side::Left, 2, {8.6, -33.5});
  receiver_ = &place(world_, Side::Left, 3, {30.0, -30.0});
  place(world_, Side::Right, 2, {20.0, 10.0});
  sim_.change_play_mode(PlayMode::KickInL);
  world_.ball.pos = {9.0, -33.5};
  sim_.kick(*passer_, 100.0, 0.0);
  steps(1);
  world_.ball.pos = {29.5, -30.0};
  world_.ball.vel.setZero();
  sim_.kick(*receiver_, 50.0, 0.0);
  EXPECT_FALSE(said("offside_l"));
}

TEST_F(OffsideRuleTest, FailedKickNearTheBallAlsoCounts) {
  passer_ = &place(world_, Side::Left, 2, {8.6, 0.0});
  receiver_ = &place(world_, Side::Left, 3, {30.0, 0.0});
  place(world_, Side::Right, 2, {20.0, 10.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {9.0, 0.0};
  sim_.kick(*passer_, 100.0, 0.0);
  steps(1);
  world_.ball.pos = {28.0, 0.0};  // 2 m away: not kickable, within 2.5 m
  world_.ball.vel.setZero();
  sim_.kick(*receiver_, 50.0, 0.0);
  EXPECT_EQ(world_.play_mode, PlayMode::OffsideL);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
