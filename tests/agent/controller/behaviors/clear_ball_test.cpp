#include "agent/controller/behaviors/clear_ball.hpp"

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

TEST(ClearBallTest, UrgentInOurThirdUnderPressure) {
  const BodyModel model = default_model();
  ClearBall clear("clear", model);
  State state = crafted_state({-40.5, 5}, 0.0, {-40, 5});
  EXPECT_DOUBLE_EQ(clear.gen_action(state).utility, 0.6);
  put_opponent(state, 9, {-38, 5});
  const Vote vote = clear.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.8);
  EXPECT_EQ(ClearBall::target({-40, 5}), Eigen::Vector2d(-10, 26));
  EXPECT_DOUBLE_EQ(body_as<cmd::Kick>(vote).power, 100.0);
  EXPECT_DOUBLE_EQ(clear.gen_action(crafted_state({-10.5, 0}, 0.0, {-10, 0})).utility, 0.15);
  EXPECT_DOUBLE_EQ(clear.gen_action(crafted_state({9.5, 0}, 0.0, {10, 0})).utility, 0.1);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
