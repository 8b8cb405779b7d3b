#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"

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

TEST(InterceptScoringAttemptTest, FindsWhereAShotCrossesTheLine) {
  const BodyModel model = default_model();
  InterceptScoringAttempt save("save", model);
  State state = crafted_state({-51, 3}, 90.0, {-40, 0}, {-2.0, 0.2});
  const auto crossing = save.goal_crossing(state);
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(crossing->y(), 6.25 * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(save.gen_action(state).utility, 0.75);
  state.self_goalie = true;
  EXPECT_DOUBLE_EQ(save.gen_action(state).utility, 0.92);
  // Too slow to arrive (reach 0.5/0.06 = 8.3 m) and wide of the post.
  state.ball.velocity = {-0.5, 0.0};
  EXPECT_FALSE(save.goal_crossing(state));
  state.ball.velocity = {-2.0, 2.0};
  EXPECT_FALSE(save.goal_crossing(state));
}

TEST(InterceptScoringAttemptTest, TheGoalieDashesBackwardsToAPointBehindIt) {
  const BodyModel model = default_model();
  InterceptScoringAttempt save("save", model);
  // Side-on, facing +y, the shot crossing 3 m to its right (−y): a back dash.
  State state = crafted_state({-51, 3}, 90.0, {-40, 0}, {-2.0, 0.0});
  state.self_goalie = true;
  Vote vote = save.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.92);
  EXPECT_DOUBLE_EQ(body_as<cmd::Dash>(vote).power, 100.0);
  EXPECT_DOUBLE_EQ(*body_as<cmd::Dash>(vote).direction, 180.0);
  // Facing the other way the same point is ahead: a plain dash.
  state.self_body_deg = -90.0;
  vote = save.gen_action(state);
  EXPECT_FALSE(body_as<cmd::Dash>(vote).direction.has_value());
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
