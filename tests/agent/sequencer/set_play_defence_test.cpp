#include "agent/sequencer/set_play_defence.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::sequencer {
namespace {

using controller::behaviors::testing::crafted_state;
using controller::behaviors::testing::put_opponent;

std::array<Eigen::Vector2d, 11> homes_442_deep() {
  using V = Eigen::Vector2d;
  return {V(-50, 0),  V(-40, -18), V(-42, -6), V(-42, 6),  V(-40, 18), V(-30, -18),
          V(-30, -6), V(-30, 6),   V(-30, 18), V(-15, -6), V(-15, 6)};
}

TEST(SetPlayDefenceTest, TheNearestHomeMakesTheWallAndEachReceiverGetsAMarker) {
  // Their kick-in at (−35, −34): the taker on the ball, two receivers near
  // it and one at the far post; one far upfield is left alone.
  controller::State state = crafted_state({-30, -6}, 0.0, {-35, -34});
  put_opponent(state, 7, {-35.3, -34.2});
  put_opponent(state, 8, {-38, -24});
  put_opponent(state, 9, {-47, 4});
  put_opponent(state, 10, {-30, -25});
  put_opponent(state, 11, {10, 0});
  const auto duties = SetPlayDefence::assign(state, homes_442_deep());
  // The goalie keeps goal.
  EXPECT_EQ(duties[0].kind, SetPlayDuty::Kind::Home);
  // The wall: 10.15 m from the ball towards the goal centre; 2's home
  // (−40, −18) is the nearest to it.
  const Eigen::Vector2d to_goal = Eigen::Vector2d(-52.5, 0) - Eigen::Vector2d(-35, -34);
  const Eigen::Vector2d wall = Eigen::Vector2d(-35, -34) + to_goal.normalized() * 10.15;
  EXPECT_EQ(duties[1].kind, SetPlayDuty::Kind::Wall);
  EXPECT_NEAR((duties[1].spot - wall).norm(), 0.0, 1e-9);
  // Receivers nearest our goal first: 9 (far post) gets 3 or 4's home, then
  // 8 and 10; the taker 7 and the far-off 11 nobody.
  int marked_9 = 0;
  int marked_8 = 0;
  int marked_10 = 0;
  for (const auto& duty : duties) {
    if (duty.kind != SetPlayDuty::Kind::Mark) {
      continue;
    }
    EXPECT_NE(duty.opponent, 7);
    EXPECT_NE(duty.opponent, 11);
    marked_9 += duty.opponent == 9 ? 1 : 0;
    marked_8 += duty.opponent == 8 ? 1 : 0;
    marked_10 += duty.opponent == 10 ? 1 : 0;
    // Out of the clearance circle.
    EXPECT_GE((duty.spot - state.ball.position).norm(), SetPlayDefence::kClearance - 1e-9);
  }
  EXPECT_EQ(marked_9, 1);
  EXPECT_EQ(marked_8, 1);
  EXPECT_EQ(marked_10, 1);
  EXPECT_EQ(duties[3].opponent, 9);
  // Far from the ball and our goal nobody stands in a wall.
  controller::State far = crafted_state({-30, -6}, 0.0, {-5, -34});
  for (const auto& duty : SetPlayDefence::assign(far, homes_442_deep())) {
    EXPECT_NE(duty.kind, SetPlayDuty::Kind::Wall);
  }
}

TEST(SetPlayDefenceTest, TheMarkerStandsGoalSideInThePassingLane) {
  // A receiver at (−40, 10) with the ball at (−40, 30): the mean of the
  // directions to our goal and to the ball, 1.5 m from him.
  const Eigen::Vector2d opponent(-40, 10);
  const Eigen::Vector2d ball(-40, 30);
  const Eigen::Vector2d spot = SetPlayDefence::mark_spot(opponent, ball);
  const Eigen::Vector2d direction =
      ((Eigen::Vector2d(-52.5, 0) - opponent).normalized() + Eigen::Vector2d(0, 1)).normalized();
  EXPECT_NEAR((spot - (opponent + 1.5 * direction)).norm(), 0.0, 1e-9);
  // A receiver 5 m from the ball: the spot is pushed out to the clearance.
  EXPECT_NEAR((SetPlayDefence::mark_spot({-40, 25}, ball) - ball).norm(), 10.15, 1e-9);
}

}  // namespace
}  // namespace hamr::agent::sequencer
