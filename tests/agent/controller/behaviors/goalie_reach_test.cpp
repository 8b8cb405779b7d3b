#include "agent/controller/behaviors/goalie_reach.hpp"

#include <gtest/gtest.h>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {
namespace {

using testing::crafted_state;
using testing::default_model;

TEST(GoalieReachTest, TheCatchReachesTheCatchableRectanglesFarCorner) {
  const BodyModel model = default_model();
  const GoalieReach reach(model);
  // l = 1.2, w = 1.0: √(1.44 + 0.25) = 1.3.
  EXPECT_NEAR(reach.catch_reach(), 1.3, 1e-12);
  // Within the length: straight at the ball.
  EXPECT_NEAR(reach.catch_direction({0.0, 1.0}), 90.0, 1e-9);
  // 1.25 m ahead, beyond the length: turned so that the ball lies at the
  // rectangle's far end (1.18 m along) and within its half width.
  const double direction = reach.catch_direction({1.25, 0.0});
  const double off = -direction * 3.141592653589793 / 180.0;
  EXPECT_NEAR(1.25 * std::cos(off), 1.18, 1e-9);
  EXPECT_LE(std::fabs(1.25 * std::sin(off)), 0.5);
}

TEST(GoalieReachTest, DashesInAnyDirectionFollowTheServersRates) {
  const BodyModel model = default_model();
  const GoalieReach reach(model);
  EXPECT_DOUBLE_EQ(reach.dash_rate(0.0), 1.0);
  EXPECT_DOUBLE_EQ(reach.dash_rate(90.0), 0.4);
  EXPECT_DOUBLE_EQ(reach.dash_rate(-180.0), 0.7);
  EXPECT_NEAR(reach.dash_rate(135.0), 0.55, 1e-12);
  EXPECT_DOUBLE_EQ(reach.dash_direction(37.4), 37.0);
  // Accel 100·0.006 = 0.6: speeds 0.6, 0.84, 0.936 (decay 0.4).
  EXPECT_NEAR(reach.dash_distance(1.0, 3), 0.6 + 0.84 + 0.936, 1e-12);
  // From rest facing +x, three dashes straight at a point square to the left.
  const State state = crafted_state({0, 0}, 0.0, {10, 10});
  const Eigen::Vector2d after = reach.after_dashes(state, {0, 10}, 3);
  EXPECT_NEAR(after.x(), 0.0, 1e-9);
  EXPECT_NEAR(after.y(), reach.dash_distance(0.4, 3), 1e-9);
  EXPECT_TRUE(reach.reaches(state, {0, 2.2}, 3, 1.3));
  EXPECT_FALSE(reach.reaches(state, {0, 3.5}, 3, 1.3));
  // The dash: full power at 90° off the body; near the target, only what
  // stops it there.
  const auto dash = reach.dash_at(state, {0, 10});
  EXPECT_DOUBLE_EQ(dash.power, 100.0);
  EXPECT_DOUBLE_EQ(*dash.direction, 90.0);
  EXPECT_NEAR(reach.dash_at(state, {0.3, 0}).power, 0.3 / 0.006, 1e-9);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
