#include "agent/controller/behaviors/direct_pass.hpp"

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

TEST(DirectPassTest, RatesAnOpenForwardPass) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  const Vote vote = pass.gen_action(state);
  // 0.3 + 0.25·(no opponent near: safe by 4 cycles or more) + 0.25·(15 + 10)/30.
  EXPECT_NEAR(vote.utility, 0.3 + 0.25 + 0.25 * 25.0 / 30.0, 1e-12);
  // 15 m arriving at 1.0: first speed 1.9.
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, 1.9 / kRateAhead, 1e-9);
}

TEST(DirectPassTest, SkipsOffsideTeamMatesAndPrefersTheHandler) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {31, 0});
  EXPECT_FALSE(pass.choose(state));
  put_teammate(state, 8, {10.5, 5});
  put_teammate(state, 10, {10.5, -5});
  EXPECT_EQ(pass.choose(state)->receiver, 8);
  pass.set_preferred(10);
  EXPECT_EQ(pass.choose(state)->receiver, 10);
}

TEST(DirectPassTest, AnOpponentWhoGetsThereFirstCutsTheRating) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // Half-way, half a metre off the line: the ball passes within his reach
  // long before the receiver has it.
  put_opponent(state, 5, {8, 0.5});
  auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->utility, 0.3 * (0.3 + 0.25 * 25.0 / 30.0), 1e-12);
  // Behind the receiver: the receiver has the ball first, by 3 cycles (the
  // opponent could only catch it rolling on past him): 3/4 of the safety
  // bonus.
  state.opponents[4].seen_cycle = -1;
  put_opponent(state, 6, {21.5, 3});
  choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->utility, 0.3 + 0.25 * 3.0 / 4.0 + 0.25 * 25.0 / 30.0, 1e-12);
}

// An opponent seen too far off to read his number, matched to none of the
// numbered estimates, still races for the pass.
TEST(DirectPassTest, AnOpponentSeenWithoutANumberCutsTheRatingToo) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  world::PlayerEstimate unnamed;
  unnamed.position = {8, 0.5};
  unnamed.seen_cycle = state.cycle;
  unnamed.confidence = 1.0;
  state.unknown_opponents.push_back(unnamed);
  const auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_NEAR(choice->utility, 0.3 * (0.3 + 0.25 * 25.0 / 30.0), 1e-12);
  // Seen 30 cycles ago he is still raced (a player out of sight has not
  // left the pitch); 41 cycles ago he no longer counts.
  state.unknown_opponents.front().seen_cycle = state.cycle - 30;
  EXPECT_NEAR(pass.choose(state)->utility, 0.3 * (0.3 + 0.25 * 25.0 / 30.0), 1e-12);
  state.unknown_opponents.front().seen_cycle = state.cycle - 41;
  EXPECT_NEAR(pass.choose(state)->utility, 0.3 + 0.25 + 0.25 * 25.0 / 30.0, 1e-12);
}

// An opponent a single cycle behind the receiver (2.5 m past him, 2 m
// aside) makes the pass contested: on our estimates a cycle is lost to a
// real opponent as often as not. Half a metre further back he is two
// cycles behind: half the safety bonus, uncut.
TEST(DirectPassTest, AReceiverFirstByASingleCycleIsContested) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  put_opponent(state, 6, {18, 2});
  const auto contested = pass.choose(state);
  ASSERT_TRUE(contested);
  EXPECT_NEAR(contested->utility, 0.3 * (0.3 + 0.25 / 4.0 + 0.25 * 25.0 / 30.0), 1e-12);
  put_opponent(state, 6, {19, 2});
  EXPECT_NEAR(pass.choose(state)->utility, 0.3 + 0.25 * 2.0 / 4.0 + 0.25 * 25.0 / 30.0, 1e-12);
}

TEST(DirectPassTest, PlaysFasterWhenTheSlowBallWouldBeIntercepted) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // 5 m off the middle of the lane: at first speed 1.9 (arriving at 1.0)
  // the ball passes x = 9 in its 6th cycle, when he has run the 3.9 m to
  // within his reach of it; at 2.5 (arriving at 1.6) it is past him first.
  put_opponent(state, 5, {9, 5});
  const auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->receiver, 9);
  EXPECT_NEAR(choice->end_speed, 1.6, 1e-12);
  EXPECT_GT(choice->utility, 0.3 + 0.25 * 25.0 / 30.0);
  EXPECT_NEAR(body_as<cmd::Kick>(pass.gen_action(state)).power, 2.5 / kRateAhead, 1e-9);
  // Faster still (2.2 at the feet) needs more than the 3.0 a ball may have:
  // right beside the lane nothing gets past him, the pass stays contested.
  put_opponent(state, 5, {9, 1.5});
  const auto cut = pass.choose(state);
  ASSERT_TRUE(cut);
  EXPECT_NEAR(cut->utility, 0.3 * (0.3 + 0.25 * 25.0 / 30.0), 1e-12);
}


TEST(DirectPassTest, PlaysFasterWhenTheSlowBallWinsByTooLittle) {
  const BodyModel model = default_model();
  DirectPass pass("direct_pass", model);
  State state = pass_state();
  put_teammate(state, 9, {15.5, 0});
  // 6.5 m off the middle of the lane: the slow ball (arriving at 1.0) is
  // the receiver's by a single cycle on our estimates, which a real
  // opponent turns into a loss; arriving at 1.6 it is his 4 or more
  // cycles ahead: the whole safety bonus.
  put_opponent(state, 5, {9, 6.5});
  const auto choice = pass.choose(state);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->receiver, 9);
  EXPECT_NEAR(choice->end_speed, 1.6, 1e-12);
  EXPECT_NEAR(choice->utility, 0.3 + 0.25 + 0.25 * 25.0 / 30.0, 1e-12);
  // Far enough off, the slow ball is safe already and stays the choice.
  put_opponent(state, 5, {9, 8});
  EXPECT_NEAR(pass.choose(state)->end_speed, 1.0, 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
