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

TEST(MarkTest, SprintsOnlyWhenHisManIsNearTheBall) {
  const BodyModel model = default_model();
  Mark mark("mark", model);
  mark.set_opponent(9);
  // 10 m behind the marking spot, facing it; the ball 60 m away: 60.
  const Eigen::Vector2d spot = mark.spot({-30, 10});
  State state = crafted_state(spot + Eigen::Vector2d(10, 0), 180.0, {30, 0});
  put_opponent(state, 9, {-30, 10});
  EXPECT_DOUBLE_EQ(body_as<cmd::Dash>(mark.gen_action(state)).power, 60.0);
  // His man near the ball: full power.
  state.ball.position = {-20, 10};
  EXPECT_DOUBLE_EQ(body_as<cmd::Dash>(mark.gen_action(state)).power, 100.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
