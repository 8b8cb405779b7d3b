#include "agent/controller/behaviors/outplay_opponent.hpp"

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

TEST(OutplayOpponentTest, KicksPastTheOpponentAhead) {
  const BodyModel model = default_model();
  OutplayOpponent outplay("outplay", model);
  State state = crafted_state({0, 0}, 0.0, {0.5, 0});
  EXPECT_EQ(outplay.gen_action(state).utility, 0.0);
  put_opponent(state, 4, {3, 0});
  const Vote vote = outplay.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.55);
  // To (7, 3): 7.159 m from the ball, arriving at 0.6.
  const double distance = std::hypot(6.5, 3.0);
  const auto plan = model.kick_for_velocity(
      state, Eigen::Vector2d(6.5, 3.0) / distance * (distance * 0.06 + 0.6));
  EXPECT_NEAR(body_as<cmd::Kick>(vote).power, plan->kick.power, 1e-9);
  EXPECT_NEAR(body_as<cmd::Kick>(vote).direction, plan->kick.direction, 1e-9);
  // An opponent behind us is no reason to outplay.
  State behind = crafted_state({0, 0}, 0.0, {0.5, 0});
  put_opponent(behind, 4, {-2, 0});
  EXPECT_EQ(outplay.gen_action(behind).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
