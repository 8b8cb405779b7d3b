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

TEST(BlockBallHolderTest, MeetsADribblerWhereHeWillBe) {
  const BodyModel model = default_model();
  BlockBallHolder block("block", model);
  // A dribbler carries the ball at 0.6 m/cycle straight at our goal; we
  // are 6 m away on that line's goal side. The spot is taken where the
  // ball will be after the cycles we need to get there (at most 5), not
  // where it is now.
  State state = crafted_state({-36, 0}, 0.0, {-30, 0});
  put_opponent(state, 9, {-29.4, 0});
  const Eigen::Vector2d run(-0.6, 0.0);
  state.opponents[8].velocity = run;
  const Eigen::Vector2d now = BlockBallHolder::spot(state.ball.position);
  const Eigen::Vector2d target = block.target(state, run);
  const int lead = std::min(5, model.cycles_to_reach(state, BlockBallHolder::spot(state.ball.position +
                                                                                   run * 5),
                                                     0.3));
  EXPECT_NEAR((target - BlockBallHolder::spot(state.ball.position + run * lead)).norm(), 0.0, 1e-9);
  EXPECT_LT(target.x(), now.x() - 1.0);
  // A holder standing still: his spot as it is.
  EXPECT_NEAR((block.target(state, Eigen::Vector2d::Zero()) - now).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
