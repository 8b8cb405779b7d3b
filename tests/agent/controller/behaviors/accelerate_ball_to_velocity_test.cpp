#include "agent/controller/behaviors/accelerate_ball_to_velocity.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::kRateAhead;
using testing::put_opponent;
using testing::put_teammate;
namespace cmd = rcss::commands;

TEST(AccelerateBallToVelocityTest, KicksTowardsTheVelocity) {
  const BodyModel model = default_model();
  AccelerateBallToVelocity accelerate("accelerate", model);
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  EXPECT_EQ(accelerate.gen_action(state).utility, 0.0);
  accelerate.set_velocity({1.0, 0.0});
  const Vote vote = accelerate.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.2);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, 1.0 / kRateAhead, 1e-9);
  state.ball.velocity = {0.98, 0.0};
  EXPECT_EQ(accelerate.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
