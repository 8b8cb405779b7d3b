#include "agent/controller/behaviors/block_ball_holder.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
namespace cmd = rcss::commands;

TEST(BlockBallHolderTest, StandsGoalSideOfTheOpponentWithTheBall) {
  const BodyModel model = default_model();
  BlockBallHolder block("block", model);
  // The ball loose at (−30, 10): nobody to block.
  State state = crafted_state({-40, 0}, 0.0, {-30, 10});
  EXPECT_EQ(block.gen_action(state).utility, 0.0);
  // An opponent has it: 1 m from the ball towards our goal, at 0.8 in our
  // half; we face away from that point, so first a turn.
  put_opponent(state, 9, {-29.5, 10.3});
  const Eigen::Vector2d to_goal = (Eigen::Vector2d(-52.5, 0) - Eigen::Vector2d(-30, 10)).normalized();
  EXPECT_NEAR((BlockBallHolder::spot({-30, 10}) - (Eigen::Vector2d(-30, 10) + to_goal)).norm(), 0.0,
              1e-12);
  const Vote vote = block.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.8);
  EXPECT_GT(std::abs(body_as<cmd::Turn>(vote).moment), 0.0);
  // Standing there: done.
  state.teammates[6].position = BlockBallHolder::spot(state.ball.position);
  EXPECT_EQ(block.gen_action(state).utility, 0.0);
  // In their half it rates 0.7.
  state = crafted_state({20, 0}, 0.0, {30, 10});
  put_opponent(state, 9, {30.5, 10.3});
  EXPECT_DOUBLE_EQ(block.gen_action(state).utility, 0.7);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
