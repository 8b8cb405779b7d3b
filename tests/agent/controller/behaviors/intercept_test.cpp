#include "agent/controller/behaviors/intercept.hpp"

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

TEST(InterceptTest, RunsToTheBallWithUtilityFromTheCycles) {
  const BodyModel model = default_model();
  Intercept intercept("intercept", model);
  const Vote vote = intercept.gen_action(crafted_state({0, 0}, 0.0, {5, 0}));
  EXPECT_NEAR(vote.utility, 0.9 - 0.5 * 5.0 / 30.0, 1e-12);
  EXPECT_EQ(body_as<cmd::Dash>(vote).power, 100.0);
}

TEST(InterceptTest, MeetsARollingBallWhereItWillBe) {
  const BodyModel model = default_model();
  Intercept intercept("intercept", model);
  // Ball 10 m ahead rolling away at 1.0: caught far ahead, later than 5.
  const Vote vote = intercept.gen_action(crafted_state({0, 0}, 0.0, {10, 0}, {1.0, 0.0}));
  EXPECT_GT(vote.utility, 0.4);
  EXPECT_LT(vote.utility, 0.9 - 0.5 * 10.0 / 30.0);
  EXPECT_EQ(intercept.gen_action(crafted_state({0, 0}, 0.0, {0.8, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
