#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"

#include <gtest/gtest.h>

#include "agent/controller/behaviors/goalie_reach.hpp"
#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
namespace cmd = rcss::commands;

TEST(InterceptScoringAttemptTest, FindsWhereAShotCrossesTheLine) {
  const BodyModel model = default_model();
  InterceptScoringAttempt save("save", model);
  State state = crafted_state({-51, 3}, 90.0, {-40, 0}, {-2.0, 0.2});
  const auto crossing = goal_crossing(model, state);
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(crossing->y(), 6.25 * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(save.gen_action(state).utility, 0.75);
  state.self_goalie = true;
  EXPECT_DOUBLE_EQ(save.gen_action(state).utility, 0.92);
  // Too slow to arrive (reach 0.5/0.06 = 8.3 m) and wide of the post.
  state.ball.velocity = {-0.5, 0.0};
  EXPECT_FALSE(goal_crossing(model, state));
  state.ball.velocity = {-2.0, 2.0};
  EXPECT_FALSE(goal_crossing(model, state));
}

TEST(InterceptScoringAttemptTest, TheGoalieDashesStraightAtTheFirstPointItCanCatch) {
  const BodyModel model = default_model();
  InterceptScoringAttempt save("save", model);
  const GoalieReach reach(model);
  // Side-on, facing +y, the shot passing 3 m to its right (−y): the first
  // cycle at which dashes at the ball bring it within 1.2 m.
  State state = crafted_state({-51, 3}, 90.0, {-40, 0}, {-2.0, 0.0});
  state.self_goalie = true;
  const auto point = save.save_point(state);
  ASSERT_TRUE(point);
  EXPECT_TRUE(point->reachable);
  for (int cycle = 1; cycle < point->cycles; ++cycle) {
    EXPECT_FALSE(reach.reaches(state, model.ball_after(state, cycle), cycle, 1.2)) << cycle;
  }
  EXPECT_TRUE(reach.reaches(state, point->ball, point->cycles, 1.2));
  // It dashes there backwards, without turning.
  Vote vote = save.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.92);
  EXPECT_DOUBLE_EQ(body_as<cmd::Dash>(vote).power, 100.0);
  EXPECT_GT(std::fabs(*body_as<cmd::Dash>(vote).direction), 120.0);
  // Facing the other way the same point is ahead.
  state.self_body_deg = -90.0;
  vote = save.gen_action(state);
  EXPECT_LT(std::fabs(*body_as<cmd::Dash>(vote).direction), 60.0);
  // Out of reach (a shot into the far corner from close in): the point
  // with the smallest gap, not reachable.
  State far = crafted_state({-51, 6}, 90.0, {-47, 0}, {-2.9, -1.2});
  far.self_goalie = true;
  const auto hopeless = save.save_point(far);
  ASSERT_TRUE(hopeless);
  EXPECT_FALSE(hopeless->reachable);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
