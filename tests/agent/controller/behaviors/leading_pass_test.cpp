#include "agent/controller/behaviors/leading_pass.hpp"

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

TEST(LeadingPassTest, PlaysAheadOfTheReceiver) {
  const BodyModel model = default_model();
  LeadingPass pass("leading_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // Of 3 m and 6 m ahead (their goal straight ahead: no third point), both
  // safe, the 6 m lead gains more: 21 m forward, the full forward bonus.
  const auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->point.x(), 21.5, 1e-12);
  EXPECT_NEAR(choice->end_speed, 0.8, 1e-12);
  EXPECT_NEAR(choice->utility, 0.28 + 0.25 + 0.25, 1e-12);
  EXPECT_NEAR(body_as<cmd::Kick>(pass.gen_action(state)).power, (21.0 * 0.06 + 0.8) / kRateAhead,
              1e-9);
}

TEST(LeadingPassTest, RatedByWhoGetsToTheBallFirst) {
  const BodyModel model = default_model();
  LeadingPass pass("leading_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // Near the spot 3 m ahead, but the ball rolls over the receiver's feet
  // first: he has it 2 cycles before the opponent, half the safety bonus.
  put_opponent(state, 5, {19, 2});
  auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->utility, 0.28 + 0.25 * 2.0 / 4.0 + 0.25 * 28.0 / 30.0, 1e-12);
  // On the lane 10 m out: he has it first.
  put_opponent(state, 6, {10, 1});
  choice = pass.choose(state);
  ASSERT_TRUE(choice);
  // The opponent has every point first now: the one gaining most (6 m
  // ahead, 21 m forward) keeps 0.3 of its rating.
  EXPECT_NEAR(choice->utility, 0.3 * (0.28 + 0.25), 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
