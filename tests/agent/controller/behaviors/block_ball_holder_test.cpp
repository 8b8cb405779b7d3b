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
  // Standing there (0.2 m further back, just out of kicking reach) facing
  // away from the ball: turn to face it (the ball in front is in tackle
  // reach); facing it: done.
  state.teammates[6].position = BlockBallHolder::spot(state.ball.position) + to_goal * 0.2;
  EXPECT_NEAR(body_as<cmd::Turn>(block.gen_action(state)).moment,
              model.turn_moment(state, model.relative_angle(state, state.ball.position)), 1e-9);
  state.self_body_deg = model.relative_angle(state, state.ball.position);
  EXPECT_EQ(block.gen_action(state).utility, 0.0);
  // In their half it rates 0.7.
  state = crafted_state({20, 0}, 0.0, {30, 10});
  put_opponent(state, 9, {30.5, 10.3});
  EXPECT_DOUBLE_EQ(block.gen_action(state).utility, 0.7);
}

TEST(BlockBallHolderTest, MeetsADribblerOnHisLineToOurGoal) {
  const BodyModel model = default_model();
  BlockBallHolder block("block", model);
  // A holder at (−25, 0) is taken to dribble at our goal at 0.8 m a cycle.
  // We stand beside him, 3 m off his line: the target is his spot at the
  // first cycle n we can be there in n cycles, not where he is now.
  State state = crafted_state({-25, 3}, 180.0, {-25, 0});
  put_opponent(state, 9, {-24.5, 0});
  const Eigen::Vector2d target = block.target(state);
  int lead = 0;
  while (model.cycles_to_reach(state, BlockBallHolder::spot({-25.0 - 0.8 * lead, 0.0}), 0.3) > lead) {
    ++lead;
  }
  EXPECT_GT(lead, 0);
  EXPECT_NEAR((target - BlockBallHolder::spot({-25.0 - 0.8 * lead, 0.0})).norm(), 0.0, 1e-9);
  // Already at his spot: it is the target as it is.
  state.teammates[6].position = BlockBallHolder::spot(state.ball.position);
  EXPECT_NEAR((block.target(state) - BlockBallHolder::spot(state.ball.position)).norm(), 0.0, 1e-12);
  // Far behind him, with no spot in time: on his line, ahead of him, never
  // nearer our goal than his spot 11 m from it.
  state.teammates[6].position = {-5, 10};
  const Eigen::Vector2d behind = block.target(state);
  EXPECT_NEAR(behind.y(), 0.0, 1e-9);
  EXPECT_LT(behind.x(), -26.0);
  EXPECT_GE((behind - Eigen::Vector2d(-52.5, 0)).norm(), 11.0 - 0.8 - 1.0 - 1e-9);
}

TEST(BlockBallHolderTest, ADribbleIsControlledTheHeldBallLooseIsNot) {
  const BodyModel model = default_model();
  BlockBallHolder block("block", model);
  // The ball 2 m ahead of an opponent, rolling away from him: his dribble.
  State state = crafted_state({-40, 5}, 0.0, {-30, 0});
  put_opponent(state, 9, {-28, 0});
  state.ball.velocity = {-0.8, 0};
  EXPECT_EQ(block.holder(state), 9);
  EXPECT_DOUBLE_EQ(block.gen_action(state).utility, 0.8);
  // Rolling towards him (a pass to him), or 4 m ahead: nobody's yet.
  state.ball.velocity = {0.8, 0};
  EXPECT_EQ(block.holder(state), 0);
  state.ball.velocity = {-0.8, 0};
  state.opponents[8].position = {-26, 0};
  EXPECT_EQ(block.holder(state), 0);
  EXPECT_EQ(block.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
