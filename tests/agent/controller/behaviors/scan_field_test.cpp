#include "agent/controller/behaviors/scan_field.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
using testing::put_teammate;

// We (7) at the centre facing +x with the ball at our feet, normal view
// (120°): team-mate 9 ahead was seen now, opponents 60° to our left 12
// cycles ago.
State with_the_ball() {
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  state.view_width = rcss::commands::ViewWidth::Normal;
  put_teammate(state, 9, {15, 0});
  put_opponent(state, 4, {10, 17});
  put_opponent(state, 5, {5, 9});
  state.opponents[3].seen_cycle = state.cycle - 12;
  state.opponents[4].seen_cycle = state.cycle - 12;
  return state;
}

TEST(ScanFieldTest, WithTheBallFeltTheHeadTurnsToTheStalestPlayers) {
  const BodyModel model = default_model();
  ScanField scan("scan_field", model);
  State state = with_the_ball();
  // The opponents lie 59.5° and 60.9° left (+y): the cone straight ahead
  // (±60°) holds one, those at 30°, 60° and 90° both; the first wins.
  const auto neck = scan.wanted_neck(state);
  ASSERT_TRUE(neck);
  EXPECT_DOUBLE_EQ(*neck, 30.0);
  const Vote vote = scan.gen_action(state);
  ASSERT_TRUE(vote.action.neck);
  EXPECT_DOUBLE_EQ(vote.action.neck->moment, *neck);
  EXPECT_DOUBLE_EQ(vote.utility, 0.55);
  // Already looking there: nothing to do.
  state.self_neck_deg = *neck;
  EXPECT_EQ(scan.gen_action(state).utility, 0.0);
}

TEST(ScanFieldTest, TheHeadStaysOnABallThatIsNotFelt) {
  const BodyModel model = default_model();
  ScanField scan("scan_field", model);
  State state = with_the_ball();
  // 4 m off: beyond visible_distance less 0.5 m.
  state.ball.position = {4, 0};
  EXPECT_FALSE(scan.wanted_neck(state));
  EXPECT_EQ(scan.gen_action(state).utility, 0.0);
  // Everyone seen this cycle: no direction is worth a look.
  state = with_the_ball();
  state.opponents[3].seen_cycle = state.cycle;
  state.opponents[4].seen_cycle = state.cycle;
  EXPECT_FALSE(scan.wanted_neck(state));
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
