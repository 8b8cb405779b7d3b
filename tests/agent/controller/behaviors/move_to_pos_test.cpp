#include "agent/controller/behaviors/move_to_pos.hpp"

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

TEST(MoveToPosTest, UtilityGrowsWithDistanceFromHome) {
  const BodyModel model = default_model();
  MoveToPos move("move_to_pos", model);
  move.set_home({-10.5, 0});
  // 10.5 m out: 0.2 + 0.3·(9.5/19); beyond 10 m it dashes at full power.
  const Vote far = move.gen_action(crafted_state({0, 0}, 180.0, {0, 0}));
  EXPECT_NEAR(far.utility, 0.2 + 0.3 * 9.5 / 19.0, 1e-12);
  EXPECT_EQ(body_as<cmd::Dash>(far).power, 100.0);
  // 5 m out: the stamina-saving 60.
  const Vote near = move.gen_action(crafted_state({-5.5, 0}, 180.0, {0, 0}));
  EXPECT_EQ(body_as<cmd::Dash>(near).power, 60.0);
  EXPECT_EQ(move.gen_action(crafted_state({-10, 0}, 180.0, {0, 0})).utility, 0.0);
}

TEST(MoveToPosTest, TiredRobotsWalkBackAtTheRecoveryRate) {
  const BodyModel model = default_model();
  MoveToPos move("move_to_pos", model);
  move.set_home({-20.5, 0});
  State state = crafted_state({0, 0}, 180.0, {0, 0});
  // Threshold (0.3 + 0.1)·8000 = 3200.
  state.teammates[6].stamina = 3300.0;
  EXPECT_EQ(body_as<cmd::Dash>(move.gen_action(state)).power, 100.0);
  state.teammates[6].stamina = 3100.0;
  EXPECT_EQ(body_as<cmd::Dash>(move.gen_action(state)).power, 45.0);
}

TEST(MoveToPosTest, FarFromTheBallAHomeIsHeldLoosely) {
  const BodyModel model = default_model();
  MoveToPos move("move_to_pos", model);
  move.set_home({-2.5, 0});
  // 2.5 m from home: near the ball (10 m) the tolerance is 2 m, so it moves;
  // 30 m from the ball it is 4 m, so it stays.
  EXPECT_GT(move.gen_action(crafted_state({0, 0}, 180.0, {10, 0})).utility, 0.0);
  EXPECT_EQ(move.gen_action(crafted_state({0, 0}, 180.0, {30, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
