#include "agent/controller/behaviors/move_to_pos_along_line.hpp"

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

TEST(MoveToPosAlongLineTest, TakesThePointAtTheDistanceAlongTheLine) {
  const BodyModel model = default_model();
  MoveToPosAlongLine cover("cover", model);
  cover.set_line({-52.5, 0}, {-32.5, 15}, 5.0);
  ASSERT_TRUE(cover.point());
  EXPECT_NEAR(cover.point()->x(), -52.5 + 4.0, 1e-12);
  EXPECT_NEAR(cover.point()->y(), 3.0, 1e-12);
  const Vote vote = cover.gen_action(crafted_state({-40, 3}, 180.0, {-32.5, 15}));
  EXPECT_DOUBLE_EQ(vote.utility, 0.4);
  cover.set_line({0, 0}, {2, 0}, 5.0);
  EXPECT_EQ(cover.point()->x(), 2.0);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
