#include "agent/controller/behaviors/kick_to.hpp"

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

TEST(KickToTest, PowerForATargetDistanceFromTheKickModel) {
  const BodyModel model = default_model();
  KickTo kick("kick_to", model);
  // 20 m ahead, still rolling at 0.5: first speed 20·0.06 + 0.5 = 1.7.
  kick.set_target({20.5, 0}, 0.5, 0.6);
  const Vote vote = kick.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.6);
  const auto command = body_as<cmd::Kick>(vote);
  EXPECT_NEAR(command.power, 1.7 / kRateAhead, 1e-9);
  EXPECT_NEAR(command.direction, 0.0, 1e-9);
}

TEST(KickToTest, AKickCutShortStillServesIfTheBallGetsThere) {
  const BodyModel model = default_model();
  KickTo kick("kick_to", model);
  // 40 m asks for 3.4, cut to 100·rate = 2.589, which still rolls 43 m.
  kick.set_target({40.5, 0}, 1.0, 0.6);
  const Vote vote = kick.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.6);
  EXPECT_DOUBLE_EQ(body_as<cmd::Kick>(vote).power, 100.0);
}

TEST(KickToTest, AKickTooWeakForTheDistanceIsRatedLower) {
  const BodyModel model = default_model();
  KickTo kick("kick_to", model);
  // Ball 0.9 m behind: rate 0.027·(1 − 0.25 − 0.25·0.515/0.7), at most
  // 1.528 per cycle, which rolls 25.5 m: short of 40.
  kick.set_target({39.1, 0}, 1.0, 0.6);
  const Vote vote = kick.gen_action(crafted_state({0, 0}, 0.0, {-0.9, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.7 * 0.6);
  EXPECT_DOUBLE_EQ(body_as<cmd::Kick>(vote).power, 100.0);
}

TEST(KickToTest, ShootsAtTheOpenGoal) {
  const BodyModel model = default_model();
  KickTo shoot("shoot", model);
  State state = crafted_state({37, 0}, 0.0, {37.5, 0});
  Vote vote = shoot.gen_action(state);
  EXPECT_NEAR(vote.utility, 0.95, 1e-12);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).direction, 0.0, 1e-9);
  // A goalie in the middle: the shot goes to the widest lane, a corner.
  put_opponent(state, 1, {51, 0});
  const auto [point, clearance] = KickTo::best_shot(state, model.server(), state.ball.position);
  EXPECT_NEAR(std::abs(point.y()), 14.02 / 2.0 - 0.8, 1e-12);
  EXPECT_GT(clearance, 3.0);
  // Too far out (40 m): no shot.
  EXPECT_EQ(shoot.gen_action(crafted_state({12, 0}, 0.0, {12.5, 0})).utility, 0.0);
  EXPECT_EQ(shoot.gen_action(crafted_state({37, 0}, 0.0, {40, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
