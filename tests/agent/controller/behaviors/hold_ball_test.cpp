#include "agent/controller/behaviors/hold_ball.hpp"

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

TEST(HoldBallTest, GoalieTurnsUpfieldAfterACatch) {
  const BodyModel model = default_model();
  HoldBall hold("hold_ball", model);
  State state = crafted_state({-48, 0}, 120.0, {-47.5, 0.2});
  state.self_goalie = true;
  state.play_mode = rcss::PlayMode::FreeKickL;
  const Vote vote = hold.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.5);
  EXPECT_DOUBLE_EQ(body_as<cmd::Turn>(vote).moment, -120.0);
  state.side = rcss::Side::Right;
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
  state.side = rcss::Side::Left;
  state.self_goalie = false;
  EXPECT_EQ(hold.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
