#include "agent/controller/behaviors/catch_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
using testing::put_teammate;
namespace cmd = rcss::commands;

TEST(CatchBallTest, GoalieCatchesTowardsTheBall) {
  const BodyModel model = default_model();
  CatchBall catcher("catch", model);
  State state = crafted_state({-50, 0}, 0.0, {-49, 0.5});
  EXPECT_EQ(catcher.gen_action(state).utility, 0.0);
  state.self_goalie = true;
  const Vote vote = catcher.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 1.0);
  EXPECT_NEAR(body_as<cmd::Catch>(vote).direction, std::atan2(0.5, 1.0) * 180.0 / 3.141592653589793,
              1e-9);
  state.play_mode = rcss::PlayMode::FreeKickL;
  EXPECT_EQ(catcher.gen_action(state).utility, 0.0);
  CatchBall fresh("catch", model);
  State outside = crafted_state({-30, 0}, 0.0, {-29, 0});
  outside.self_goalie = true;
  EXPECT_EQ(fresh.gen_action(outside).utility, 0.0);
}

TEST(CatchBallTest, BeyondTheCatchableLengthTheGoalieCatchesWithTheRectangleTurned) {
  const BodyModel model = default_model();
  CatchBall catcher("catch", model);
  // 1.25 m straight ahead: beyond l = 1.2, within √(1.2² + 0.5²) − 0.05.
  State state = crafted_state({-50, 0}, 0.0, {-48.75, 0});
  state.self_goalie = true;
  const Vote vote = catcher.gen_action(state);
  ASSERT_DOUBLE_EQ(vote.utility, 1.0);
  // In the catch direction's frame the ball lies inside the rectangle.
  const double off = -body_as<cmd::Catch>(vote).direction * 3.141592653589793 / 180.0;
  EXPECT_LE(1.25 * std::cos(off), 1.2);
  EXPECT_LE(std::fabs(1.25 * std::sin(off)), 0.5);
  // 1.3 m away: out of reach with the margin.
  CatchBall fresh("catch", model);
  State far = state;
  far.ball.position = {-48.7, 0};
  EXPECT_EQ(fresh.gen_action(far).utility, 0.0);
  // After a catch, catch_ban_cycle (5) cycles without one.
  state.ball.position = {-49, 0};
  for (int cycle = 101; cycle < 105; ++cycle) {
    state.cycle = cycle;
    EXPECT_EQ(catcher.gen_action(state).utility, 0.0) << cycle;
  }
  state.cycle = 105;
  EXPECT_DOUBLE_EQ(catcher.gen_action(state).utility, 1.0);
}

// A ball a team-mate kicked last is not caught (a back pass), unless it
// would roll into our goal out of the goalie's kickable area: a free kick
// in the box is better than a goal.
TEST(CatchBallTest, ABackPassIsNotCaughtUnlessItIsGoingIn) {
  const BodyModel model = default_model();
  State state = crafted_state({-50, 3}, 0.0, {-49, 3.5}, {0.3, 0.4});
  state.self_goalie = true;
  state.catch_is_back_pass = true;
  CatchBall catcher("catch", model);
  EXPECT_EQ(catcher.gen_action(state).utility, 0.0);
  // At 1.5 m/cycle towards the goal's middle it would cross the line.
  state.ball.velocity = {-1.5, -1.2};
  EXPECT_DOUBLE_EQ(catcher.gen_action(state).utility, 1.0);
  // ... but one the goalie can kick it kicks away.
  CatchBall fresh("catch", model);
  state.ball.position = {-49.3, 3.3};
  EXPECT_EQ(fresh.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
