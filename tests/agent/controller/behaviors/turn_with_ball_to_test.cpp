#include "agent/controller/behaviors/turn_with_ball_to.hpp"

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

TEST(TurnWithBallToTest, MovesTheBallFirstThenTurns) {
  const BodyModel model = default_model();
  TurnWithBallTo turn("turn_with_ball", model);
  turn.set_direction(180.0);
  // Ball in front, we want to face back: kick it behind us first.
  const Vote kick = turn.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}));
  EXPECT_DOUBLE_EQ(kick.utility, 0.2);
  EXPECT_NEAR(std::abs(body_as<cmd::Kick>(kick).direction), 180.0, 1e-9);
  // Ball already behind: turn.
  const Vote turned = turn.gen_action(crafted_state({0, 0}, 0.0, {-0.5, 0}));
  EXPECT_DOUBLE_EQ(std::abs(body_as<cmd::Turn>(turned).moment), 180.0);
  EXPECT_EQ(turn.gen_action(crafted_state({0, 0}, 175.0, {-0.5, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
