#include "agent/controller/behaviors/choose_view_width.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using rcss::commands::ViewWidth;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
using testing::put_teammate;

TEST(ChooseViewWidthTest, TheWidthFollowsTheDistanceToTheBall) {
  const BodyModel model = default_model();
  ChooseViewWidth view("choose_view_width", model);
  // 8 m off: narrow, seen every cycle.
  State state = crafted_state({0, 0}, 0.0, {8, 0});
  EXPECT_EQ(view.wanted(state), ViewWidth::Narrow);
  const Vote vote = view.gen_action(state);
  ASSERT_TRUE(vote.action.view);
  EXPECT_EQ(vote.action.view->width, ViewWidth::Narrow);
  EXPECT_DOUBLE_EQ(vote.utility, 0.5);
  // Already narrow: nothing to send.
  state.view_width = ViewWidth::Narrow;
  EXPECT_EQ(view.gen_action(state).utility, 0.0);
  // 30 m: normal; 45 m: wide; unknown or before the kick-off: wide.
  EXPECT_EQ(view.wanted(crafted_state({0, 0}, 0.0, {30, 0})), ViewWidth::Normal);
  EXPECT_EQ(view.wanted(crafted_state({0, 0}, 0.0, {45, 0})), ViewWidth::Wide);
  State unknown = crafted_state({0, 0}, 0.0, {8, 0});
  unknown.ball.seen_cycle = -1;
  EXPECT_EQ(view.wanted(unknown), ViewWidth::Wide);
  State before = crafted_state({0, 0}, 0.0, {8, 0});
  before.play_mode = rcss::PlayMode::BeforeKickOff;
  EXPECT_EQ(view.wanted(before), ViewWidth::Wide);
}

TEST(ChooseViewWidthTest, AQuietBallMoreThanTenMetresOffNeedsOnlyTheNormalView) {
  const BodyModel model = default_model();
  ChooseViewWidth view("choose_view_width", model);
  State state = crafted_state({0, 0}, 0.0, {15, 0});
  EXPECT_EQ(view.wanted(state), ViewWidth::Normal);
  // Someone within 5 m of it: narrow.
  put_opponent(state, 9, {18, 2});
  EXPECT_EQ(view.wanted(state), ViewWidth::Narrow);
  state = crafted_state({0, 0}, 0.0, {15, 0});
  put_teammate(state, 9, {12, 1});
  EXPECT_EQ(view.wanted(state), ViewWidth::Narrow);
}

// The distance is to where the ball will first be played: a ball 45 m off
// rolling at us is far while an opponent has it there now, 23 m off when
// the first to reach it gets there in 12 cycles.
TEST(ChooseViewWidthTest, TheDistanceIsToWhereTheBallWillBePlayed) {
  const BodyModel model = default_model();
  ChooseViewWidth view("choose_view_width", model);
  State state = crafted_state({0, 0}, 0.0, {45, 0}, {-2.5, 0});
  state.high_level.opponent_cycles = 0;
  EXPECT_EQ(view.wanted(state), ViewWidth::Wide);
  state.high_level.opponent_cycles = 12;
  EXPECT_EQ(view.wanted(state), ViewWidth::Normal);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
