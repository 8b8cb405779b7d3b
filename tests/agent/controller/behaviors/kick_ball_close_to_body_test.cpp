#include "agent/controller/behaviors/kick_ball_close_to_body.hpp"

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

TEST(KickBallCloseToBodyTest, ParksTheBallInFront) {
  const BodyModel model = default_model();
  KickBallCloseToBody close("close", model);
  // Ball at the side, 0.5 m to the left: it should go 0.651 m ahead.
  const State state = crafted_state({0, 0}, 0.0, {0, 0.5});
  EXPECT_NEAR(close.spot(state).x(), 0.6 * 1.085, 1e-12);
  const Vote vote = close.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.15);
  const auto plan = model.kick_for_velocity(state, close.spot(state) - state.ball.position);
  ASSERT_TRUE(plan);
  EXPECT_EQ(body_as<cmd::Kick>(vote), plan->kick);
  EXPECT_LT(body_as<cmd::Kick>(vote).direction, 0.0);
  EXPECT_EQ(close.gen_action(crafted_state({0, 0}, 0.0, {0.651, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
