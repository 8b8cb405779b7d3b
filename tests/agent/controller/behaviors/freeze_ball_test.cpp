#include "agent/controller/behaviors/freeze_ball.hpp"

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

TEST(FreezeBallTest, CancelsTheBallVelocity) {
  const BodyModel model = default_model();
  FreezeBall freeze("freeze", model);
  const Vote vote = freeze.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}, {0.5, 0.0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.25);
  const auto kick = body_as<cmd::Kick>(vote);
  EXPECT_NEAR(kick.power, 0.5 / kRateAhead, 1e-9);
  EXPECT_NEAR(std::abs(kick.direction), 180.0, 1e-9);
  EXPECT_EQ(freeze.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0}, {0.05, 0.0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
