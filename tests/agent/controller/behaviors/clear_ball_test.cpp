#include "agent/controller/behaviors/clear_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rcss/geometry/angles.hpp"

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


TEST(ClearBallTest, TurnsAwayFromAnOpponentOnItsLine) {
  const BodyModel model = default_model();
  ClearBall clear("clear", model);
  State state = crafted_state({-40.5, 5}, 35.0, {-40, 5});
  const Eigen::Vector2d from = state.ball.position;
  const double aim = rcss::geometry::angle_of(ClearBall::target(from) - from);
  // Nobody about: straight at the aim (35° off upfield), out of reach.
  auto open = clear.choose(state);
  ASSERT_TRUE(open);
  EXPECT_NEAR(rcss::geometry::angle_of(open->sequence.final_velocity), aim, 0.02);
  EXPECT_FALSE(open->opponent_cycle);
  // An opponent 5 m out on that line has the ball in a cycle or two; the
  // clearance goes 20° or more beside him, where nobody reaches it for
  // longer, and never back towards our goal.
  put_opponent(state, 9, from + rcss::geometry::polar(5.0, aim));
  const auto turned = clear.choose(state);
  ASSERT_TRUE(turned);
  const double direction = rcss::geometry::angle_of(turned->sequence.final_velocity);
  EXPECT_GE(std::fabs(rcss::geometry::normalize_rad(direction - aim)),
            rcss::geometry::deg_to_rad(20.0) - 0.02);
  EXPECT_LE(std::fabs(direction), rcss::geometry::deg_to_rad(85.0));
  ASSERT_TRUE(turned->opponent_cycle.value_or(100) > 2) << *turned->opponent_cycle;
  EXPECT_GE(turned->sequence.final_velocity.norm(), 2.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
