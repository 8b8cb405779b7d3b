#include "agent/controller/behaviors/defend_goal_line.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
namespace cmd = rcss::commands;
namespace geo = rcss::geometry;

// The angle at `at` between the directions to the two shot targets 0.6 m
// inside the posts, split by the direction to `point`: {left part, right part}.
std::pair<double, double> split(const Eigen::Vector2d& at, const Eigen::Vector2d& point) {
  const auto deg = [&](const Eigen::Vector2d& p) { return geo::rad_to_deg(geo::angle_of(p - at)); };
  return {std::fabs(geo::normalize_deg(deg({-52.5, 6.41}) - deg(point))),
          std::fabs(geo::normalize_deg(deg(point) - deg({-52.5, -6.41})))};
}

TEST(DefendGoalLineTest, AgainstAFarBallTheGoalieStandsOnTheBisectorOfTheShotAngle) {
  const BodyModel model = default_model();
  DefendGoalLine defend("defend", model);
  State state = crafted_state({-51.5, 0}, 0.0, {-30, 17});
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
  state.self_goalie = true;
  // The ball 28.2 m out: the deepest spot is 6 m from the goal centre (25%,
  // at most 6), where every shot of the grid is covered, on the bisector.
  const Eigen::Vector2d spot = defend.spot(state);
  const auto [left, right] = split(state.ball.position, spot);
  EXPECT_NEAR(left, right, 1e-6);
  EXPECT_GE((spot - Eigen::Vector2d(-52.5, 0)).norm(), 6.0);
  EXPECT_LE((spot - Eigen::Vector2d(-52.5, 0)).norm(), 6.25);
  EXPECT_EQ(defend.coverage(state.ball.position, spot).covered, 27);
  EXPECT_DOUBLE_EQ(defend.gen_action(state).utility, 0.45);
  // Near the corner flag: at least 1 m off the line, inside the mouth.
  state.ball.position = {-52, 30};
  EXPECT_GE(defend.spot(state).x(), -51.5);
  EXPECT_LE(std::fabs(defend.spot(state).y()), 6.51);
}

TEST(DefendGoalLineTest, AgainstAShotFrom12mTheSpotIsTheBestRatedOfThePointsTried) {
  const BodyModel model = default_model();
  DefendGoalLine defend("defend", model);
  // 12 m out, 40° off the centre line.
  const Eigen::Vector2d ball(-52.5 + 12.0 * std::cos(geo::deg_to_rad(40.0)),
                             12.0 * std::sin(geo::deg_to_rad(40.0)));
  State state = crafted_state({-51.5, 0}, 0.0, ball);
  state.self_goalie = true;
  const Eigen::Vector2d spot = defend.spot(state);
  // Between the old rule's depth (25% of 12 m = 3 m) and half the ball's
  // distance, rated at least as well as the old rule's spot on the line to
  // the goal centre (one of the points tried) and the bisector's deepest.
  const Eigen::Vector2d old_spot = Eigen::Vector2d(-52.5, 0) + 3.0 * (ball - Eigen::Vector2d(-52.5, 0)) / 12.0;
  const double out = (spot - Eigen::Vector2d(-52.5, 0)).norm();
  EXPECT_GE(out, 3.0 - 1e-9);
  EXPECT_LE(out, 6.0 + 1e-9);
  const auto rating = defend.coverage(ball, spot);
  EXPECT_FALSE(defend.coverage(ball, old_spot).better_than(rating));
  const Eigen::Vector2d to_near = (Eigen::Vector2d(-52.5, 6.41) - ball).normalized();
  const Eigen::Vector2d to_far = (Eigen::Vector2d(-52.5, -6.41) - ball).normalized();
  const Eigen::Vector2d bisector = (to_near + to_far).normalized();
  const double along = bisector.dot(ball - Eigen::Vector2d(-52.5, 0));
  const double s = -along - std::sqrt(along * along - 144.0 + 9.0);
  EXPECT_FALSE(defend.coverage(ball, ball + bisector * s).better_than(rating));
  EXPECT_GT(rating.covered, 0);
  // A shot at ball_speed_max into the corner is beyond it; one at the goalie is not.
  EXPECT_GT(defend.shot_gap(ball, spot, {-52.5, -6.41}, 3.0), 0.0);
  EXPECT_LE(defend.shot_gap(ball, spot, spot + (spot - ball).normalized() * 2.0, 2.0), 0.0);
  // The same straight in front: on the centre line.
  state.ball.position = {-40.5, 0};
  EXPECT_NEAR(defend.spot(state).y(), 0.0, 1e-9);
}

TEST(DefendGoalLineTest, AtItsSpotTheGoalieTurnsSideOnAndStepsWithoutTurning) {
  const BodyModel model = default_model();
  DefendGoalLine defend("defend", model);
  State state = crafted_state({-51.5, 0}, 0.0, {-30, 0});
  state.self_goalie = true;
  // Standing there, facing the ball: it turns nearly side-on, the ball 60°
  // off its body (inside the catch's ±90°; both directions are 60° off, the
  // first, +60°, is taken).
  state.teammates[6].position = defend.spot(state);
  const Vote turn = defend.gen_action(state);
  EXPECT_DOUBLE_EQ(turn.utility, 0.45);
  EXPECT_NEAR(body_as<cmd::Turn>(turn).moment, 60.0, 1e-9);
  // Side-on already: nothing to do.
  state.self_body_deg = 80.0;
  EXPECT_EQ(defend.gen_action(state).utility, 0.0);
  // 1.5 m to its left of the spot (behind its body): a back dash, no turn.
  state.self_body_deg = 90.0;
  state.teammates[6].position = defend.spot(state) + Eigen::Vector2d(0, 1.5);
  const Vote step = defend.gen_action(state);
  EXPECT_DOUBLE_EQ(step.utility, 0.45);
  EXPECT_NEAR(std::fabs(*body_as<cmd::Dash>(step).direction), 180.0, 1e-9);
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
