#include "agent/controller/behaviors/block_ball_holder.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

// Goal-side of the ball by this much (within tackle_dist of it).
constexpr double kGoalSide = 1.0;
constexpr double kTolerance = 0.3;
// At most this many cycles of the holder's run are anticipated.
constexpr int kMaxLead = 5;
// Facing the ball within this, a tackle has it in front.
constexpr double kFaceTolerance = 15.0;

}  // namespace

Eigen::Vector2d BlockBallHolder::spot(const Eigen::Vector2d& ball) {
  const Eigen::Vector2d to_goal = our_goal() - ball;
  const double length = to_goal.norm();
  return length <= kGoalSide ? our_goal() : Eigen::Vector2d(ball + to_goal / length * kGoalSide);
}

Eigen::Vector2d BlockBallHolder::target(const State& state, const Eigen::Vector2d& holder_velocity) const {
  Eigen::Vector2d ahead = state.ball.position;
  for (int pass = 0; pass < 2; ++pass) {
    const int lead = std::min(kMaxLead, model().cycles_to_reach(state, spot(ahead), kTolerance));
    ahead = state.ball.position + holder_velocity * lead;
  }
  return spot(ahead);
}

Vote BlockBallHolder::do_gen_action(const State& state) {
  if (!state.ball.known() || model().kickable(state)) {
    return {};
  }
  const double opponent_kickable =
      rcss::params::PlayerType::from_defaults(model().server()).kickable_area(model().server());
  int holder = 0;
  if (nearest_opponent(state, state.ball.position, &holder) > opponent_kickable || holder == 0) {
    return {};
  }
  const double utility = state.ball.position.x() < 0.0 ? 0.8 : 0.7;
  const Eigen::Vector2d velocity = state.opponents[static_cast<std::size_t>(holder - 1)].velocity;
  if (const auto command =
          model().go_to(state, target(state, velocity), kTolerance, model().server().max_dash_power)) {
    return body_vote(*command, utility);
  }
  const double off = model().relative_angle(state, state.ball.position);
  if (std::fabs(off) <= kFaceTolerance) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, off)}, utility);
}

}  // namespace hamr::agent::controller::behaviors
