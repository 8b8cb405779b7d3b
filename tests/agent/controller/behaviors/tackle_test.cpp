#include "agent/controller/behaviors/tackle.hpp"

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

TEST(TackleTest, ProbabilityFromTheTackleModel) {
  const BodyModel model = default_model();
  Tackle tackle("tackle", model);
  State state = crafted_state({0, 0}, 0.0, {1.5, 0});
  EXPECT_NEAR(tackle.success_probability(state), 1.0 - std::pow(0.75, 6.0), 1e-12);
  // The opponent does not control the ball yet.
  EXPECT_EQ(tackle.gen_action(state).utility, 0.0);
  put_opponent(state, 9, {2, 0});
  const Vote vote = tackle.gen_action(state);
  EXPECT_NEAR(vote.utility, 0.85 * (1.0 - std::pow(0.75, 6.0)), 1e-12);
  EXPECT_NEAR(body_as<cmd::Tackle>(vote).direction, 0.0, 1e-9);
  // Sideways offset counts through tackle_width.
  state.ball.position = {1.0, 0.5};
  EXPECT_NEAR(tackle.success_probability(state),
              1.0 - std::pow(0.5, 6.0) - std::pow(0.5 / 1.25, 6.0), 1e-12);
  // Behind: tackle_back_dist is 0, no chance.
  state.ball.position = {-1.5, 0};
  EXPECT_EQ(tackle.success_probability(state), 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
