#include "agent/controller/behaviors/align_neck_with_body.hpp"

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

TEST(AlignNeckWithBodyTest, TurnsTheNeckBack) {
  const BodyModel model = default_model();
  AlignNeckWithBody align("align", model);
  State state = crafted_state({0, 0}, 0.0, {5, 0});
  EXPECT_EQ(align.gen_action(state).utility, 0.0);
  state.self_neck_deg = 30.0;
  const Vote vote = align.gen_action(state);
  EXPECT_DOUBLE_EQ(vote.utility, 0.1);
  EXPECT_EQ(vote.action.to_rcss(), "(turn_neck -30)");
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
