#include "sim/referee/rules/penalty_rule.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tests/sim/referee/referee_fixture.hpp"

namespace hamr::sim::referee::rules {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::place;

constexpr double kPi = 3.141592653589793;

// The last extra half ends 0–0; each team has a goalie and one player in
// the centre circle.
class PenaltyRuleTest : public testing::RefereeFixture {
 protected:
  void end_extra_time_tied() {
    place(world_, Side::Left, 1, {-50.0, 0.0}, 0.0, true);
    place(world_, Side::Left, 2, {-2.0, 2.0});
    place(world_, Side::Right, 1, {50.0, 0.0}, kPi, true);
    place(world_, Side::Right, 2, {2.0, -2.0}, kPi);
    world_.play_mode = PlayMode::PlayOn;
    world_.time = 7999;
    world_.half = 4;
    steps(1);
  }
  bool is_ready() const {
    return world_.play_mode == PlayMode::PenaltyReadyL ||
           world_.play_mode == PlayMode::PenaltyReadyR;
  }
  int count(const std::string& prefix) const {
    return static_cast<int>(std::count_if(
        listener_.messages.begin(), listener_.messages.end(),
        [&](const std::string& m) { return m.rfind(prefix, 0) == 0; }));
  }
};

TEST_F(PenaltyRuleTest, TiedMatchGoesToPenalties) {
  end_extra_time_tied();
  ASSERT_GE(listener_.messages.size(), 2U);
  EXPECT_EQ(listener_.messages[0].rfind("penalty_onfield_", 0), 0U);
  EXPECT_EQ(listener_.messages[1].rfind("penalty_setup_", 0), 0U);
  EXPECT_FALSE(said("time_up"));
  EXPECT_DOUBLE_EQ(std::fabs(world_.ball.pos.x()), 10.0);
}

TEST_F(PenaltyRuleTest, TakerShootsAndScores) {
  end_extra_time_tied();
  for (int i = 0; i < 100 && !is_ready(); ++i) steps(1);
  ASSERT_TRUE(is_ready());
  const Side taker_side = world_.play_mode == PlayMode::PenaltyReadyL ? Side::Left : Side::Right;
  world::Player& taker = world_.player(taker_side, 2);
  // Put the taker right behind the ball, facing the goal, and shoot.
  const double goal_x = world_.ball.pos.x() < 0.0 ? -52.5 : 52.5;
  const double dir = goal_x < 0.0 ? kPi : 0.0;
  taker.pos = world_.ball.pos - Eigen::Vector2d(std::cos(dir), 0.0) * 0.4;
  taker.body = dir;
  taker.pending_body = dir;
  sim_.kick(taker, 100.0, 0.0);
  EXPECT_EQ(world_.play_mode,
            taker_side == Side::Left ? PlayMode::PenaltyTakenL : PlayMode::PenaltyTakenR);
  for (int i = 0; i < 150 && world_.team(taker_side).penalty_scored == 0; ++i) steps(1);
  EXPECT_EQ(world_.team(taker_side).penalty_scored, 1);
  EXPECT_EQ(last_message(), taker_side == Side::Left ? "penalty_score_l" : "penalty_score_r");
  steps(11);
  EXPECT_EQ(world_.play_mode,
            taker_side == Side::Left ? PlayMode::PenaltySetupR : PlayMode::PenaltySetupL);
}

TEST_F(PenaltyRuleTest, NobodyShootingEndsInADraw) {
  end_extra_time_tied();
  for (int i = 0; i < 5000 && world_.play_mode != PlayMode::TimeOver; ++i) steps(1);
  EXPECT_EQ(world_.play_mode, PlayMode::TimeOver);
  EXPECT_TRUE(said("penalty_draw"));
  EXPECT_EQ(world_.teams[0].penalty_missed + world_.teams[1].penalty_missed, 21);
  EXPECT_EQ(count("penalty_miss_"), 21);
}

}  // namespace
}  // namespace hamr::sim::referee::rules
