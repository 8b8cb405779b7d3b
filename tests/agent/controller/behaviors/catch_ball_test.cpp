#include "agent/controller/behaviors/catch_ball.hpp"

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

TEST(CatchBallTest, GoalieCatchesTowardsTheBall) {
  const BodyModel model = default_model();
  CatchBall catcher("catch", model);
  State state = crafted_state({-50, 0}, 0.0, {-49, 0.5});
  EXPECT_EQ(catcher.gen_action(state).utility, 0.0);
  state.self_goalie = true;
  const Vote vote = catcher.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 1.0);
  EXPECT_NEAR(body_as<cmd::Catch>(vote).direction, std::atan2(0.5, 1.0) * 180.0 / 3.141592653589793,
              1e-9);
  state.play_mode = rcss::PlayMode::FreeKickL;
  EXPECT_EQ(catcher.gen_action(state).utility, 0.0);
  State outside = crafted_state({-30, 0}, 0.0, {-29, 0});
  outside.self_goalie = true;
  EXPECT_EQ(catcher.gen_action(outside).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
