#include "agent/controller/behaviors/turn_neck_to_object.hpp"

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

TEST(TurnNeckToObjectTest, LooksAtTheBallWithinTheNeckRange) {
  const BodyModel model = default_model();
  TurnNeckToObject look("look", model);
  State state = crafted_state({0, 0}, 0.0, {5, 5});
  Vote vote = look.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.5);
  ASSERT_TRUE(vote.action.neck);
  EXPECT_NEAR(vote.action.neck->moment, 45.0, 1e-9);
  EXPECT_FALSE(vote.action.body);
  // Behind to the left: the neck stops at maxneckang 90, from −30 that is 120.
  state.ball.position = {-5, 1};
  state.self_neck_deg = -30.0;
  vote = look.gen_action(state);
  ASSERT_TRUE(vote.action.neck);
  EXPECT_NEAR(vote.action.neck->moment, 120.0, 1e-9);
  state.ball.position = {5, 0};
  state.self_neck_deg = 0.5;
  EXPECT_EQ(look.gen_action(state).utility, 0.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
