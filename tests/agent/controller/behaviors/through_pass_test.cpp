#include "agent/controller/behaviors/through_pass.hpp"

#include <gtest/gtest.h>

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

// We (7) hold the ball at the centre; their goalie and a defender set the
// offside line at x = 30.
State pass_state() {
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 1, {50, 0});
  put_opponent(state, 2, {30, -20});
  return state;
}

TEST(ThroughPassTest, PlaysIntoTheSpaceBehindTheLine) {
  const BodyModel model = default_model();
  ThroughPass pass("through_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // 14.5 m short of the line: too far for a through ball.
  EXPECT_FALSE(pass.choose(state));
  put_teammate(state, 9, {22, 0});
  const auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->point.x(), 35.0, 1e-12);
  EXPECT_NEAR(choice->utility, 0.75, 1e-12);
  // 34.5 m arriving at 0.5: first speed 2.57, within one kick.
  const Vote vote = pass.gen_action(state);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, 2.57 / kRateAhead, 1e-9);
  EXPECT_NEAR(vote.utility, 0.75, 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
