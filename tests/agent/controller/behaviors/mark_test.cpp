#include "agent/controller/behaviors/mark.hpp"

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

TEST(MarkTest, StandsGoalSideOfTheOpponent) {
  const BodyModel model = default_model();
  Mark mark("mark", model);
  State state = crafted_state({-20, 0}, 180.0, {30, 0});
  put_opponent(state, 9, {-30, 10});
  EXPECT_EQ(mark.gen_action(state).utility, 0.0);
  mark.set_opponent(9);
  const Eigen::Vector2d to_goal = Eigen::Vector2d(-22.5, -10).normalized();
  EXPECT_NEAR((mark.spot({-30, 10}) - (Eigen::Vector2d(-30, 10) + 2.0 * to_goal)).norm(), 0.0,
              1e-12);
  EXPECT_DOUBLE_EQ(mark.gen_action(state).utility, 0.6);
  state.ball.position = {-20, 10};
  EXPECT_DOUBLE_EQ(mark.gen_action(state).utility, 0.7);
  state.teammates[6].position = mark.spot({-30, 10});
  EXPECT_EQ(mark.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
