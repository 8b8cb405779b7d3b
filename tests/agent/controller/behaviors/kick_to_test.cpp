#include "agent/controller/behaviors/kick_to.hpp"

#include "agent/controller/behaviors/kick_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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
  // 40 m asks for 3.4, cut to 100·rate = 2.589, which still rolls 43 m (a
  // second kick would not add speed to a ball already in front).
  kick.set_target({40.5, 0}, 1.0, 0.6);
  const Vote vote = kick.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.6);
  EXPECT_DOUBLE_EQ(body_as<cmd::Kick>(vote).power, 100.0);
}

TEST(KickToTest, ABallBehindIsFirstKickedToWhereTheSecondKickIsFast) {
  const BodyModel model = default_model();
  KickTo kick("kick_to", model);
  // Ball 0.9 m behind: one kick gives at most 100·0.027·(1 − 0.25 −
  // 0.25·0.515/0.7) = 1.528 (25.5 m of roll), short of 40 m; two kicks, the
  // first bringing the ball round in front, get the 2.6 needed.
  kick.set_target({39.1, 0}, 1.0, 0.6);
  const State state = crafted_state({0, 0}, 0.0, {-0.9, 0});
  const Vote vote = kick.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.6);
  const auto plan = KickPlanner(model, state).plan({40.0 * 0.06 + 1.0, 0.0});
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->steps, 2);
  EXPECT_TRUE(plan->reaches);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, plan->kick.power, 1e-9);
  EXPECT_LT(plan->kick.power, 100.0);
}

TEST(KickToTest, AKickTooWeakForTheDistanceIsRatedLower) {
  const BodyModel model = default_model();
  KickTo kick("kick_to", model);
  // 52 m on, even ball_speed_max (3.0, two kicks from a ball 0.9 m behind)
  // rolls only 50 m.
  kick.set_target({51.1, 0}, 1.0, 0.6);
  const Vote vote = kick.gen_action(crafted_state({0, 0}, 0.0, {-0.9, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.7 * 0.6);
}

TEST(KickToTest, ShootsAtTheOpenGoal) {
  const BodyModel model = default_model();
  KickTo shoot("shoot", model);
  State state = crafted_state({37, 0}, 0.0, {37.5, 0});
  // No one there: the centre, a safe shot from 15 m.
  Vote vote = shoot.gen_action(state);
  EXPECT_NEAR(vote.utility, 0.97, 1e-12);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).direction, 0.0, 1e-9);
  // A goalie off centre to the left (y > 0) reaches every point but the far
  // corner: the shot goes there, still safe.
  put_opponent(state, 1, {51, 3.5});
  state.opponents[0].goalie = true;
  auto shot = KickTo::best_shot(model, state);
  ASSERT_TRUE(shot);
  EXPECT_NEAR(shot->point.y(), -(14.02 / 2.0 - 0.8), 1e-12);
  EXPECT_TRUE(shot->safe);
  EXPECT_NEAR(shot->speed, 100.0 * kRateAhead, 1e-9);
  // A defender on that corner's line as well: no safe shot is left; the
  // unsafe one is rated by its lane and distance (15 m: all of 0.85).
  put_opponent(state, 2, {45, -3.0});
  shot = KickTo::best_shot(model, state);
  ASSERT_TRUE(shot);
  EXPECT_FALSE(shot->safe);
  const double distance = (shot->point - state.ball.position).norm();
  EXPECT_NEAR(shoot.gen_action(state).utility,
              0.85 * std::clamp((shot->clearance - 0.5) / 2.5, 0.0, 1.0) *
                  (1.0 - std::clamp((distance - 18.0) / 12.0, 0.0, 1.0)),
              1e-12);
  // Too far out (40 m): no shot.
  EXPECT_EQ(shoot.gen_action(crafted_state({12, 0}, 0.0, {12.5, 0})).utility, 0.0);
  EXPECT_EQ(shoot.gen_action(crafted_state({37, 0}, 0.0, {40, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
