#include "agent/controller/behaviors/block_ball_holder.hpp"

#include "agent/controller/behaviors/situation.hpp"

namespace hamr::agent::controller::behaviors {

namespace {

// Goal-side of the ball by this much (within tackle_dist of it).
constexpr double kGoalSide = 1.0;
constexpr double kTolerance = 0.3;

}  // namespace

Eigen::Vector2d BlockBallHolder::spot(const Eigen::Vector2d& ball) {
  const Eigen::Vector2d to_goal = our_goal() - ball;
  const double length = to_goal.norm();
  return length <= kGoalSide ? our_goal() : Eigen::Vector2d(ball + to_goal / length * kGoalSide);
}

Vote BlockBallHolder::do_gen_action(const State& state) {
  if (!state.ball.known() || model().kickable(state)) {
    return {};
  }
  const double opponent_kickable =
      rcss::params::PlayerType::from_defaults(model().server()).kickable_area(model().server());
  if (nearest_opponent(state, state.ball.position) > opponent_kickable) {
    return {};
  }
  const auto command = model().go_to(state, spot(state.ball.position), kTolerance,
                                     model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, state.ball.position.x() < 0.0 ? 0.8 : 0.7);
}

}  // namespace hamr::agent::controller::behaviors
