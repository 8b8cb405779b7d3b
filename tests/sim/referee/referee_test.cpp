#include "sim/referee/referee.hpp"

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

class RefereeTest : public testing::RefereeFixture {
 protected:
  Referee& ref() { return sim_.referee(); }
};

TEST_F(RefereeTest, ChangePlayModeAnnouncesAndRecordsTheTakingSide) {
  ref().change_play_mode(PlayMode::KickInR);
  EXPECT_EQ(world_.play_mode, PlayMode::KickInR);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"kick_in_r"}));
  EXPECT_EQ(listener_.modes, (std::vector<PlayMode>{PlayMode::KickInR}));
  EXPECT_EQ(ref().set_play_side(), Side::Right);
  ref().change_play_mode(PlayMode::OffsideR);
  EXPECT_EQ(ref().set_play_side(), Side::Left);
}

TEST_F(RefereeTest, GoalModesAreAnnouncedWithTheScore) {
  ref().award_goal(Side::Right);
  ref().change_play_mode(PlayMode::GoalR);
  ref().award_goal(Side::Right);
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"goal_r_1", "goal_r_2"}));
  EXPECT_EQ(listener_.score_changes, 2);
  EXPECT_EQ(world_.team(Side::Right).score, 2);
}

TEST_F(RefereeTest, SecondYellowCardIsRed) {
  world::Player& p = place(world_, Side::Left, 5, {10.0, 10.0});
  ref().yellow_card(p);
  EXPECT_EQ(p.card, world::Card::Yellow);
  EXPECT_FALSE(p.sent_off);
  ref().yellow_card(p);
  EXPECT_EQ(listener_.messages,
            (std::vector<std::string>{"yellow_card_l_5", "yellow_card_l_5", "red_card_l_5"}));
  EXPECT_EQ(p.card, world::Card::Red);
  EXPECT_TRUE(p.sent_off);
  EXPECT_EQ(p.pos, Eigen::Vector2d(-15.0, -37.0));
  EXPECT_NE(p.state & world::state_bits::kRedCard, 0U);
}

TEST_F(RefereeTest, ClearPlayersFromBallKeepsTheClearanceDistance) {
  world::Player& r = place(world_, Side::Right, 2, {1.0, 0.0});
  world::Player& l = place(world_, Side::Left, 2, {-1.0, 0.0});
  world_.ball.pos = {0.0, 0.0};
  ref().clear_players_from_ball(Side::Right);
  EXPECT_NEAR(r.pos.x(), 9.15 + 0.3 + 1e-5, 1e-9);
  EXPECT_EQ(l.pos, Eigen::Vector2d(-1.0, 0.0));
}

TEST_F(RefereeTest, DropBallLeavesThePenaltyAreaAndRestartsPlay) {
  ref().drop_ball({-50.0, 3.0});
  EXPECT_EQ(listener_.messages, (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_NEAR(world_.ball.pos.x(), -36.0, 1e-9);
  EXPECT_NEAR(world_.ball.pos.y(), 20.16, 1e-9);
}

class RefereeCoachModeTest : public testing::RefereeFixture {
 protected:
  static rcss::params::ServerParams coach_params() {
    rcss::params::ServerParams p = testing::noiseless_params();
    p.coach = true;
    return p;
  }
  RefereeCoachModeTest() : RefereeFixture(coach_params()) {}
};

TEST_F(RefereeCoachModeTest, CoachModeWithoutRefereeScoresNothing) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {52.3, 0.0};
  world_.ball.vel = {1.0, 0.0};
  steps(3);
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_EQ(world_.team(Side::Left).score, 0);
  sim_.change_play_mode(PlayMode::FreeKickL);  // the trainer still can
  EXPECT_EQ(last_message(), "free_kick_l");
}

}  // namespace
}  // namespace hamr::sim::referee
