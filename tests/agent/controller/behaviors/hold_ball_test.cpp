#include "agent/controller/behaviors/hold_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(HoldBallTest, GoalieTurnsUpfieldAfterACatch) {
  const BodyModel model = default_model();
  HoldBall hold("hold_ball", model);
  State state = crafted_state({-48, 0}, 120.0, {-47.5, 0.2});
  state.self_goalie = true;
  state.play_mode = rcss::PlayMode::FreeKickL;
  const Vote vote = hold.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.5);
  EXPECT_DOUBLE_EQ(body_as<cmd::Turn>(vote).moment, -120.0);
  state.side = rcss::Side::Right;
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
  state.side = rcss::Side::Left;
  state.self_goalie = false;
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
}

TEST(HoldBallTest, APressedFieldPlayerKeepsTheBallOnTheFarSide) {
  const BodyModel model = default_model();
  HoldBall hold("hold_ball", model);
  // Ball 0.5 m ahead, an opponent 2 m ahead: next cycle he reaches 1.085 +
  // 0.6 m (kickable area and one full dash) around (2, 0). The spot
  // farthest from him is 85% of our kickable area behind us, (−0.922, 0),
  // 2.922 − 1.685 m out of his reach.
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 5, {2, 0});
  const auto keep = hold.keep_spot(state);
  ASSERT_TRUE(keep);
  EXPECT_NEAR(keep->spot.x(), -0.85 * 1.085, 1e-9);
  EXPECT_NEAR(keep->spot.y(), 0.0, 1e-9);
  EXPECT_NEAR(keep->margin, 2.0 + 0.85 * 1.085 - 1.685, 1e-9);
  const Vote vote = hold.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.28);
  const auto kick = body_as<cmd::Kick>(vote);
  EXPECT_NEAR(kick.power, (0.5 + 0.85 * 1.085) / kRateAhead, 1e-9);
  EXPECT_NEAR(std::fabs(kick.direction), 180.0, 1e-9);
}

TEST(HoldBallTest, AFieldPlayerHoldsOnlyWhenPressedAndWhereNobodyReaches) {
  const BodyModel model = default_model();
  HoldBall hold("hold_ball", model);
  // Nobody within 4 m of the ball: nothing to hold against.
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 5, {4.6, 0});
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
  // Four opponents 1.3 m around us reach every spot of our kickable area.
  put_opponent(state, 5, {1.3, 0});
  put_opponent(state, 6, {-1.3, 0});
  put_opponent(state, 8, {0, 1.3});
  put_opponent(state, 9, {0, -1.3});
  EXPECT_FALSE(hold.keep_spot(state));
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
  // Not in play-on (a free kick of ours): the taker does not dribble.
  state.play_mode = rcss::PlayMode::FreeKickL;
  put_opponent(state, 6, {-10, 0});
  put_opponent(state, 8, {-10, 10});
  put_opponent(state, 9, {-10, -10});
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
