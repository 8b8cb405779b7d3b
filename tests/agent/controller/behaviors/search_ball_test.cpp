#include "agent/controller/behaviors/search_ball.hpp"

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

TEST(SearchBallTest, TurnsHalfTheViewAngleWhenTheBallIsLost) {
  const BodyModel model = default_model();
  SearchBall search("search_ball", model);
  State state = crafted_state({0, 0}, 0.0, {5, 0});
  EXPECT_EQ(search.gen_action(state).utility, 0.0);
  state.ball.seen_cycle = -1;
  const Vote lost = search.gen_action(state);
  EXPECT_DOUBLE_EQ(lost.utility, 1.0);
  EXPECT_DOUBLE_EQ(body_as<cmd::Turn>(lost).moment, 39.6);
  // Seen 6 cycles ago: 0.9·(6 − 3)/(9 − 3).
  state.ball.seen_cycle = 94;
  EXPECT_NEAR(search.gen_action(state).utility, 0.45, 1e-12);
  state.ball.seen_cycle = 97;
  EXPECT_NEAR(search.gen_action(state).utility, 0.3, 1e-12);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
