#include "agent/controller/behaviors/intercept_close.hpp"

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

TEST(InterceptCloseTest, OnlyWithinTwoCycles) {
  const BodyModel model = default_model();
  InterceptClose close("intercept_close", model);
  EXPECT_EQ(close.gen_action(crafted_state({0, 0}, 0.0, {5, 0})).utility, 0.0);
  const Vote vote = close.gen_action(crafted_state({0, 0}, 0.0, {1.5, 0}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.95);
  EXPECT_TRUE(std::holds_alternative<cmd::Dash>(*vote.action.body));
  EXPECT_EQ(close.gen_action(crafted_state({0, 0}, 0.0, {0.5, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
