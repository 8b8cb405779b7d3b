#include "agent/controller/behaviors/dribble.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
namespace cmd = rcss::commands;

TEST(DribbleTest, GoesStraightAtGoalInOpenSpace) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  const State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  const auto plan = dribble.safe_plan(state);
  ASSERT_TRUE(plan);
  // Nobody near: the fastest of the three speeds, straight at goal, and we
  // have it back several metres on.
  EXPECT_NEAR(plan->velocity.x(), 1.1, 1e-9);
  EXPECT_NEAR(plan->velocity.y(), 0.0, 1e-9);
  EXPECT_GT(plan->gain, 3.0);
  const Vote vote = dribble.gen_action(state);
  EXPECT_NEAR(vote.utility, 0.45 + 0.25 * std::min(1.0, (plan->gain - 1.0) / 4.0), 1e-12);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, 1.1 / testing::kRateAhead, 1e-9);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).direction, 0.0, 1e-9);
}

TEST(DribbleTest, SwervesAroundAnOpponentAhead) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 4, {4, 0});
  const auto plan = dribble.safe_plan(state);
  ASSERT_TRUE(plan);
  // Straight on he gets there first; the ball goes off the line, to where
  // we have it before him.
  EXPECT_GT(std::fabs(std::atan2(plan->velocity.y(), plan->velocity.x())), 0.4);
  EXPECT_GT(std::abs(body_as<cmd::Kick>(dribble.gen_action(state)).direction), 20.0);
}

TEST(DribbleTest, HemmedInItIsALastResort) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  // Opponents 2 m ahead and on both sides: no kick is ours again first.
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 4, {2.5, 0});
  put_opponent(state, 5, {1.0, 2.0});
  put_opponent(state, 6, {1.0, -2.0});
  put_opponent(state, 7, {-1.5, 1.5});
  put_opponent(state, 8, {-1.5, -1.5});
  EXPECT_FALSE(dribble.safe_plan(state));
  const Vote vote = dribble.gen_action(state);
  EXPECT_GT(vote.utility, 0.0);
  EXPECT_LE(vote.utility, 0.35);
}

TEST(DribbleTest, ASafeDribbleThatGainsNoGroundOnlyKeepsTheBall) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  // A wall of opponents 3 m upfield: only sideways and backwards kicks are
  // ours again first; they keep the ball at 0.3, below a pass.
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  int unum = 2;
  for (const double y : {-6.0, -3.0, 0.0, 3.0, 6.0}) {
    put_opponent(state, unum++, {3.0, y});
  }
  const auto plan = dribble.safe_plan(state);
  ASSERT_TRUE(plan);
  EXPECT_LT(plan->gain, 1.0);
  EXPECT_NEAR(dribble.gen_action(state).utility, 0.3, 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
