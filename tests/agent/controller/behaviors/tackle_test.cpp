#include "agent/controller/behaviors/tackle.hpp"

#include <gtest/gtest.h>

#include "agent/controller/behaviors/interception.hpp"
#include "tests/agent/controller/behaviors/crafted_state.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {
namespace {

using testing::body_as;
using testing::crafted_state;
using testing::default_model;
using testing::put_opponent;
namespace cmd = rcss::commands;

TEST(TackleTest, ProbabilityFromTheTackleModel) {
  const BodyModel model = default_model();
  Tackle tackle("tackle", model);
  State state = crafted_state({0, 0}, 0.0, {1.5, 0});
  EXPECT_NEAR(tackle.success_probability(state), 1.0 - std::pow(0.75, 6.0), 1e-12);
  // The opponent does not control the ball yet.
  EXPECT_EQ(tackle.gen_action(state).utility, 0.0);
  // Sideways offset counts through tackle_width.
  state.ball.position = {1.0, 0.5};
  EXPECT_NEAR(tackle.success_probability(state),
              1.0 - std::pow(0.5, 6.0) - std::pow(0.5 / 1.25, 6.0), 1e-12);
  // Behind: tackle_back_dist is 0, no chance.
  state.ball.position = {-1.5, 0};
  EXPECT_EQ(tackle.success_probability(state), 0.0);
}

TEST(TackleTest, ASureTackleOutvotesEveryInterceptionAnUnsureOneDoesNot) {
  const BodyModel model = default_model();
  Tackle tackle("tackle", model);
  // p = 1 − 0.75^6 = 0.82 with the opponent on the ball: decisive.
  State state = crafted_state({0, 0}, 0.0, {1.5, 0});
  put_opponent(state, 9, {2, 0});
  EXPECT_NEAR(tackle.gen_action(state).utility, 0.97, 1e-12);
  // p = 1 − 0.85^6 = 0.62 in midfield: 0.6·p, below Intercept.
  state.ball.position = {1.7, 0};
  put_opponent(state, 9, {2.3, 0});
  const double p = 1.0 - std::pow(0.85, 6.0);
  EXPECT_NEAR(tackle.gen_action(state).utility, 0.6 * p, 1e-12);
  // The same 0.62 within 20 m of our goal is worth the risk.
  state = crafted_state({-38, 0}, 0.0, {-36.3, 0});
  put_opponent(state, 9, {-35.7, 0});
  EXPECT_NEAR(tackle.gen_action(state).utility, 0.97, 1e-12);
}

TEST(TackleTest, TheBallGoesUpfieldNotWhereTheBodyFacesAway) {
  const BodyModel model = default_model();
  Tackle tackle("tackle", model);
  const auto& server = model.server();
  // Running back towards our goal beside a dribbler: the ball in front,
  // rolling at 0.5 towards our goal.
  State state = crafted_state({-30, 0}, 180.0, {-31.4, 0}, {-0.5, 0});
  put_opponent(state, 9, {-31.0, 0.9});
  // Towards their goal is straight behind the body: no push at all.
  EXPECT_NEAR((tackle.ball_velocity_after(state, 180.0) - state.ball.velocity).norm(), 0.0, 1e-12);
  // Straight ahead: the full 100·tackle_power_rate, towards our goal,
  // capped at ball_speed_max.
  EXPECT_NEAR(server.max_tackle_power * server.tackle_power_rate, 2.7, 1e-12);
  EXPECT_NEAR(tackle.ball_velocity_after(state, 0.0).x(), -server.ball_speed_max, 1e-12);
  const auto choice = tackle.best_direction(state);
  ASSERT_TRUE(choice);
  // The chosen one turns the ball's course away from our goal (more than
  // 60° off it), away from the dribbler beside it, and no other direction
  // rates higher.
  const Eigen::Vector2d to_goal = Eigen::Vector2d(-52.5, 0.0) - state.ball.position;
  EXPECT_LT(choice->ball_velocity.normalized().dot(to_goal.normalized()), 0.5);
  EXPECT_LT(choice->ball_velocity.y(), 0.0);
  const Vote vote = tackle.gen_action(state);
  EXPECT_NEAR(body_as<cmd::Tackle>(vote).direction, choice->direction, 1e-12);
  const double best = *tackle.rating(state, choice->direction);
  for (int d = -180; d < 180; d += 10) {
    EXPECT_LE(tackle.rating(state, d).value_or(0.0), best) << d;
  }
  // Straight on towards our goal rates 0.
  EXPECT_NEAR(tackle.rating(state, 0.0).value_or(0.0), 0.0, 1e-12);
}

TEST(TackleTest, NeverIntoOurOwnGoal) {
  const BodyModel model = default_model();
  Tackle tackle("tackle", model);
  // On our goal line, facing it, the ball in front: every push that rolls
  // into the mouth is out.
  State state = crafted_state({-49.8, 0}, 180.0, {-51.2, 0});
  put_opponent(state, 9, {-51.5, 0.8});
  const auto choice = tackle.best_direction(state);
  ASSERT_TRUE(choice);
  const BallPath path(model.server(), state.ball.position, choice->ball_velocity, 30);
  for (int k = 0; k <= path.horizon(); ++k) {
    EXPECT_FALSE(path.at(k).x() < -52.5 && std::fabs(path.at(k).y()) < 8.01) << k;
  }
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors

namespace hamr::agent::controller::behaviors {
namespace {

TEST(TackleTest, NoTackleThroughADribblersBack) {
  const BodyModel model = testing::default_model();
  Tackle tackle("tackle", model);
  // We are at (0, 0) facing +x, the ball 1.2 m ahead, the dribbler 0.7 m
  // ahead between us and it, running away from us (body 0°): a charge.
  State state = testing::crafted_state({0, 0}, 0.0, {1.2, 0});
  testing::put_opponent(state, 5, {0.7, 0.1});
  state.opponents[4].body_deg = 0.0;
  EXPECT_TRUE(tackle.charges(state));
  EXPECT_EQ(tackle.gen_action(state).utility, 0.0);
  // Facing us, or beside the line to the ball, he is no charge.
  state.opponents[4].body_deg = 180.0;
  EXPECT_FALSE(tackle.charges(state));
  state.opponents[4].body_deg = 0.0;
  state.opponents[4].position = {1.4, 0.9};
  EXPECT_FALSE(tackle.charges(state));
  // His body unknown: assumed his back.
  state.opponents[4].position = {0.7, 0.1};
  state.opponents[4].body_deg.reset();
  EXPECT_TRUE(tackle.charges(state));
}

}  // namespace
}  // namespace hamr::agent::controller::behaviors
