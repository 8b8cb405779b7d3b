#include "agent/controller/behaviors/teleport_to_pos.hpp"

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

TEST(TeleportToPosTest, MovesOnlyWhereTheServerAllowsIt) {
  const BodyModel model = default_model();
  TeleportToPos teleport("teleport", model);
  teleport.set_position({-10, 2});
  State state = crafted_state({-30, 5}, 0.0, {0, 0});
  state.play_mode = rcss::PlayMode::BeforeKickOff;
  const Vote vote = teleport.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 1.0);
  EXPECT_EQ(vote.action.to_rcss(), "(move -10 2)");
  state.play_mode = rcss::PlayMode::GoalR;
  EXPECT_DOUBLE_EQ(teleport.gen_action(state).utility, 1.0);
  state.play_mode = rcss::PlayMode::PlayOn;
  EXPECT_EQ(teleport.gen_action(state).utility, 0.0);
  state.play_mode = rcss::PlayMode::BeforeKickOff;
  state.teammates[6].position = {-10.2, 2.1};
  EXPECT_EQ(teleport.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
