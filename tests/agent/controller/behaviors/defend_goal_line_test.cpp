#include "agent/controller/behaviors/defend_goal_line.hpp"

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

TEST(DefendGoalLineTest, GoalieShadowsTheBallOnTheLine) {
  const BodyModel model = default_model();
  DefendGoalLine defend("defend", model);
  State state = crafted_state({-51.5, 0}, 0.0, {-30, 17});
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
  state.self_goalie = true;
  EXPECT_NEAR(defend.spot(state).y(), 14.02 / 2.0 - 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(defend.spot(state).x(), -51.5);
  EXPECT_DOUBLE_EQ(defend.gen_action(state).utility, 0.45);
  state.ball.position = {-30, 0};
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
