#include "agent/controller/behaviors/situation.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
using testing::put_teammate;
namespace cmd = rcss::commands;

TEST(SituationTest, ModeOwnerResolvesTheSuffix) {
  State state = crafted_state({0, 0}, 0.0, {0, 0});
  state.play_mode = rcss::PlayMode::KickInL;
  EXPECT_EQ(mode_owner(state), ModeOwner::Us);
  state.side = rcss::Side::Right;
  EXPECT_EQ(mode_owner(state), ModeOwner::Them);
  // An offside by the left team is the right team's free kick.
  state.play_mode = rcss::PlayMode::OffsideL;
  EXPECT_EQ(mode_owner(state), ModeOwner::Us);
  state.play_mode = rcss::PlayMode::PlayOn;
  EXPECT_EQ(mode_owner(state), ModeOwner::None);
}

TEST(SituationTest, OffsideLineIsTheSecondDeepestOpponent) {
  State state = crafted_state({0, 0}, 0.0, {5, 0});
  EXPECT_DOUBLE_EQ(offside_line(state), 5.0);
  put_opponent(state, 1, {50, 0});
  put_opponent(state, 2, {30, 3});
  put_opponent(state, 3, {20, 3});
  EXPECT_DOUBLE_EQ(offside_line(state), 30.0);
  state.ball.position = {40, 0};
  EXPECT_DOUBLE_EQ(offside_line(state), 40.0);
}

TEST(SituationTest, LaneClearanceAndNearestOpponent) {
  State state = crafted_state({0, 0}, 0.0, {0, 0});
  EXPECT_DOUBLE_EQ(lane_clearance(state, {0, 0}, {10, 0}), 100.0);
  put_opponent(state, 4, {5, 2});
  put_opponent(state, 5, {12, 0});
  EXPECT_DOUBLE_EQ(lane_clearance(state, {0, 0}, {10, 0}), 2.0);
  int unum = 0;
  EXPECT_DOUBLE_EQ(nearest_opponent(state, {12, 1}, &unum), 1.0);
  EXPECT_EQ(unum, 5);
  EXPECT_DOUBLE_EQ(ramp(3.0, 1.0, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(ramp(9.0, 1.0, 5.0), 1.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
