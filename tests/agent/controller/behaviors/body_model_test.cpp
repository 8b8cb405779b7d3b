#include "agent/controller/behaviors/body_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::controller::behaviors {
namespace {

using testing::crafted_state;
using testing::default_model;
using testing::kRateAhead;

TEST(BodyModelTest, KickableAreaAndKickableBall) {
  const BodyModel model = default_model();
  EXPECT_DOUBLE_EQ(model.kickable_area(), 0.3 + 0.085 + 0.7);
  EXPECT_TRUE(model.kickable(crafted_state({0, 0}, 0.0, {1.08, 0})));
  EXPECT_FALSE(model.kickable(crafted_state({0, 0}, 0.0, {1.09, 0})));
}

TEST(BodyModelTest, KickRateFollowsDistanceAndDirection) {
  const BodyModel model = default_model();
  EXPECT_NEAR(model.kick_rate(crafted_state({0, 0}, 0.0, {0.5, 0})), kRateAhead, 1e-12);
  // Ball straight behind: the direction term costs another quarter.
  EXPECT_NEAR(model.kick_rate(crafted_state({0, 0}, 0.0, {-0.5, 0})),
              0.027 * (1.0 - 0.25 - 0.25 * 0.115 / 0.7), 1e-12);
  EXPECT_EQ(model.kick_rate(crafted_state({0, 0}, 0.0, {3, 0})), 0.0);
}

TEST(BodyModelTest, KickForVelocityGivesPowerFromTheKickRate) {
  const BodyModel model = default_model();
  const auto plan = model.kick_for_velocity(crafted_state({0, 0}, 0.0, {0.5, 0}), {1.7, 0.0});
  ASSERT_TRUE(plan);
  EXPECT_NEAR(plan->kick.power, 1.7 / kRateAhead, 1e-9);
  EXPECT_NEAR(plan->kick.direction, 0.0, 1e-9);
  EXPECT_TRUE(plan->reaches);
  EXPECT_NEAR(plan->ball_velocity.x(), 1.7, 1e-12);
}

TEST(BodyModelTest, KickDirectionIsRelativeToTheBody) {
  const BodyModel model = default_model();
  // Body faces +y (90°); a kick towards +x is 90° to the right: −90.
  const auto plan = model.kick_for_velocity(crafted_state({0, 0}, 90.0, {0, 0.5}), {1.0, 0.0});
  ASSERT_TRUE(plan);
  EXPECT_NEAR(plan->kick.direction, -90.0, 1e-9);
}

TEST(BodyModelTest, KickTooStrongIsCutAtMaxPower) {
  const BodyModel model = default_model();
  const auto plan = model.kick_for_velocity(crafted_state({0, 0}, 0.0, {0.5, 0}), {3.0, 0.0});
  ASSERT_TRUE(plan);
  EXPECT_DOUBLE_EQ(plan->kick.power, 100.0);
  EXPECT_NEAR(plan->ball_velocity.x(), 100.0 * kRateAhead, 1e-9);
  EXPECT_FALSE(plan->reaches);
}

TEST(BodyModelTest, BallMotionDecays) {
  const BodyModel model = default_model();
  EXPECT_NEAR(model.first_speed(20.0, 0.5), 20.0 * 0.06 + 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(model.first_speed(60.0, 1.0), 3.0);
  EXPECT_NEAR(model.ball_travel(1.7, 10), 1.7 * (1.0 - std::pow(0.94, 10)) / 0.06, 1e-12);
  const State state = crafted_state({0, 0}, 0.0, {10, 0}, {1.0, 0.0});
  EXPECT_NEAR(model.ball_after(state, 2).x(), 10.0 + 1.0 + 0.94, 1e-12);
}

TEST(BodyModelTest, TurnMomentUndoesInertia) {
  const BodyModel model = default_model();
  State state = crafted_state({0, 0}, 0.0, {10, 0});
  state.self_velocity = {0.5, 0.0};
  EXPECT_DOUBLE_EQ(model.turn_moment(state, 30.0), 30.0 * (1.0 + 5.0 * 0.5));
  EXPECT_DOUBLE_EQ(model.turn_moment(state, 60.0), 180.0);
  EXPECT_DOUBLE_EQ(model.turn_moment(state, -60.0), -180.0);
}

TEST(BodyModelTest, DashPowerForSpeed) {
  const BodyModel model = default_model();
  State state = crafted_state({0, 0}, 0.0, {10, 0});
  EXPECT_NEAR(model.dash_power_for_speed(state, 0.3), 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(model.dash_power_for_speed(state, 1.05), 100.0);
  state.self_velocity = {0.24, 0.0};
  EXPECT_NEAR(model.dash_power_for_speed(state, 0.6), 60.0, 1e-9);
  // A tired robot (effort 0.8) needs more power for the same speed.
  state.self_effort = 0.8;
  EXPECT_NEAR(model.dash_power_for_speed(state, 0.6), 75.0, 1e-9);
}

TEST(BodyModelTest, InterceptOfAStillBallFiveMetresAhead) {
  const BodyModel model = default_model();
  // 5 − 1.085 = 3.915 m to cover; full dashes cover 0.6, 1.44, 2.376,
  // 3.3504, 4.34 m: five cycles.
  const auto plan = model.intercept(crafted_state({0, 0}, 0.0, {5, 0}), 50);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->cycles, 5);
  EXPECT_NEAR(plan->point.x(), 5.0, 1e-12);
  // Facing away costs the turns first: 180° at rest is one turn.
  EXPECT_EQ(model.cycles_to_reach(crafted_state({0, 0}, 180.0, {5, 0}), {5, 0}, 1.085), 6);
}

TEST(BodyModelTest, TheChaseDashesOnWhenTheBallIsWithinReachOfTheBodyLine) {
  const BodyModel model = default_model();
  // Ball at rest 6 m ahead, 0.6 m aside (5.7° off the body): within the
  // control radius (1.085 − 0.1) of the body line, so no turn: six full
  // dashes cover 5.336 m, and the ball is then √(0.664² + 0.6²) = 0.895 m
  // away. Turning first would take 7 (5 dashes cover 4.34 of the 5.045).
  EXPECT_DOUBLE_EQ(model.control_radius(), 1.085 - 0.1);
  const auto plan = model.intercept(crafted_state({0, 0}, 0.0, {6, 0.6}), 50);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->cycles, 6);
  EXPECT_EQ(plan->turns, 0);
  ASSERT_TRUE(std::holds_alternative<rcss::commands::Dash>(plan->command));
  EXPECT_EQ(std::get<rcss::commands::Dash>(plan->command).power, 100.0);
  EXPECT_FALSE(std::get<rcss::commands::Dash>(plan->command).direction);
}

TEST(BodyModelTest, TheChaseDashesBackForABallJustBehind) {
  const BodyModel model = default_model();
  // Ball at rest 1.6 m behind: two back dashes (back_dash_rate 0.7:
  // 0.42, then 0.588) carry us 1.008 m, within 0.985 of it; turning (one
  // turn at rest) and dashing once covers 0.6 m: not enough, 3 cycles.
  const auto plan = model.intercept(crafted_state({0, 0}, 0.0, {-1.6, 0}), 50);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->cycles, 2);
  EXPECT_EQ(plan->turns, 0);
  EXPECT_DOUBLE_EQ(std::fabs(plan->dash_direction), 180.0);
  ASSERT_TRUE(std::holds_alternative<rcss::commands::Dash>(plan->command));
  const auto dash = std::get<rcss::commands::Dash>(plan->command);
  EXPECT_EQ(dash.power, 100.0);
  ASSERT_TRUE(dash.direction);
  EXPECT_DOUBLE_EQ(std::fabs(*dash.direction), 180.0);
}

TEST(BodyModelTest, TheChaseTurnsWhenThatIsFaster) {
  const BodyModel model = default_model();
  // Ball at rest 6 m to the left: one turn, then six dashes (5.336 m of
  // the 5.015): 7 cycles; the turn is this cycle's command.
  const auto plan = model.intercept(crafted_state({0, 0}, 0.0, {0, 6}), 50);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->cycles, 7);
  EXPECT_EQ(plan->turns, 1);
  ASSERT_TRUE(std::holds_alternative<rcss::commands::Turn>(plan->command));
  EXPECT_DOUBLE_EQ(std::get<rcss::commands::Turn>(plan->command).moment, 90.0);
}

TEST(BodyModelTest, TheChaseWaitsForABallThatComesToUs) {
  const BodyModel model = default_model();
  // Ball 3 m ahead rolling at us at 1.2: one dash cannot meet it (1.8 m
  // away then), after two cycles it is 0.672 m away with no dash at all:
  // the plan faces it.
  const auto plan = model.intercept(crafted_state({0, 0}, 10.0, {3, 0}, {-1.2, 0}), 50);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->cycles, 2);
  EXPECT_NEAR(plan->point.x(), 3.0 - 1.2 - 1.2 * 0.94, 1e-12);
  ASSERT_TRUE(std::holds_alternative<rcss::commands::Turn>(plan->command));
  EXPECT_NEAR(std::get<rcss::commands::Turn>(plan->command).moment, -10.0, 1e-9);
}

TEST(BodyModelTest, GoToTurnsThenDashes) {
  const BodyModel model = default_model();
  const State state = crafted_state({0, 0}, 0.0, {5, 0});
  const auto ahead = model.go_to(state, {10, 0}, 1.0, 100.0);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(std::get<rcss::commands::Dash>(*ahead).power, 100.0);
  const auto left = model.go_to(state, {0, 10}, 1.0, 100.0);
  ASSERT_TRUE(left);
  EXPECT_DOUBLE_EQ(std::get<rcss::commands::Turn>(*left).moment, 90.0);
  // Close to the target the dash does not overshoot: 0.5 m → power 83.33.
  const auto near = model.go_to(state, {0.5, 0}, 0.1, 100.0);
  ASSERT_TRUE(near);
  EXPECT_NEAR(std::get<rcss::commands::Dash>(*near).power, 0.5 / 0.006, 1e-9);
  EXPECT_FALSE(model.go_to(state, {0.5, 0}, 1.0, 100.0));
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
