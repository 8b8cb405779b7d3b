#include "agent/controller/behaviors/go_to.hpp"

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

TEST(GoToTest, DashesToATargetAheadWithItsUtility) {
  const BodyModel model = default_model();
  GoTo go_to("go_to", model, 0.6);
  const State state = crafted_state({0, 0}, 0.0, {20, 0});
  EXPECT_EQ(go_to.gen_action(state).utility, 0.0);
  go_to.set_target({10, 0});
  const Vote vote = go_to.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.6);
  EXPECT_EQ(body_as<cmd::Dash>(vote).power, 100.0);
}

TEST(GoToTest, TurnsFirstAndDeclinesOnArrival) {
  const BodyModel model = default_model();
  GoTo go_to("go_to", model);
  go_to.set_target({-10, 0});
  EXPECT_DOUBLE_EQ(body_as<cmd::Turn>(go_to.gen_action(crafted_state({0, 0}, 0.0, {0, 0}))).moment,
                   180.0);
  EXPECT_EQ(go_to.gen_action(crafted_state({-9.5, 0}, 0.0, {0, 0})).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
