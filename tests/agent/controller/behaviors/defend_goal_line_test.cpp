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

TEST(DefendGoalLineTest, GoalieNarrowsTheAngleOnTheLineToTheBall) {
  const BodyModel model = default_model();
  DefendGoalLine defend("defend", model);
  State state = crafted_state({-51.5, 0}, 0.0, {-30, 17});
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
  state.self_goalie = true;
  // The ball 28.2 m out: 25% of that (7.05 m, at most 6) from the goal
  // centre towards it.
  const Eigen::Vector2d to_ball(22.5, 17.0);
  const Eigen::Vector2d expected =
      Eigen::Vector2d(-52.5, 0) + 6.0 * to_ball / to_ball.norm();
  EXPECT_NEAR((defend.spot(state) - expected).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(defend.gen_action(state).utility, 0.45);
  // A shot from 12 m: 3 m out; near the corner flag: at least 1 m off the
  // line, inside the mouth (|y| ≤ 6.51).
  state.ball.position = {-40.5, 0};
  EXPECT_NEAR((defend.spot(state) - Eigen::Vector2d(-49.5, 0)).norm(), 0.0, 1e-12);
  state.ball.position = {-52, 30};
  EXPECT_DOUBLE_EQ(defend.spot(state).x(), -51.5);
  EXPECT_NEAR(defend.spot(state).y(), 6.0, 1e-3);
  // Standing there, facing the ball: it turns side-on (both square
  // directions are 90° off its body; the first, +90°, is taken).
  state.ball.position = {-30, 0};
  state.teammates[6].position = defend.spot(state);
  const Vote turn = defend.gen_action(state);
  EXPECT_DOUBLE_EQ(turn.utility, 0.45);
  EXPECT_NEAR(body_as<cmd::Turn>(turn).moment, 90.0, 1e-9);
  // Side-on already: nothing to do.
  state.self_body_deg = 80.0;
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
