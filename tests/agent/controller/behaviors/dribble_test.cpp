#include "agent/controller/behaviors/dribble.hpp"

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

TEST(DribbleTest, GoesStraightAtGoalInOpenSpace) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  const Vote vote = dribble.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}));
  EXPECT_NEAR(vote.utility, 0.7, 1e-12);
  // 5 m, rolling at 0.5 there: first speed 0.8.
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, 0.8 / kRateAhead, 1e-9);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).direction, 0.0, 1e-9);
}

TEST(DribbleTest, SwervesAroundAnOpponentAhead) {
  const BodyModel model = default_model();
  Dribble dribble("dribble", model);
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(state, 4, {4, 0});
  const Vote vote = dribble.gen_action(state);
  EXPECT_LT(vote.utility, 0.7);
  EXPECT_GT(std::abs(body_as<cmd::Kick>(vote).direction), 20.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
