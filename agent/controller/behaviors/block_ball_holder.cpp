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
constexpr int kMaxLead = 20;
// His run is not followed nearer our goal than this (the penalty mark):
// from there he shoots.
constexpr double kNearestBlock = 11.0;
// A ball rolling at least this fast sets a dribbler's course.
constexpr double kRollingSpeed = 0.2;
// A dribbler's ground a cycle (a player's top speed is 1.05; kicking
// costs him cycles).
constexpr double kDribblePace = 0.8;
// The run aims within this part of the distance to the spot (at least the
// tolerance): a spot that moves with the estimate of the holder's run does
// not make it turn every cycle.
constexpr double kAimPart = 0.15;
// A ball kicked ahead of a dribbler is still his this far from him.
constexpr double kDribbleReach = 3.0;
// Facing the ball within this, a tackle has it in front.
constexpr double kFaceTolerance = 15.0;

}  // namespace

Eigen::Vector2d BlockBallHolder::spot(const Eigen::Vector2d& ball) {
  const Eigen::Vector2d to_goal = our_goal() - ball;
  const double length = to_goal.norm();
  return length <= kGoalSide ? our_goal() : Eigen::Vector2d(ball + to_goal / length * kGoalSide);
}

int BlockBallHolder::holder(const State& state) const {
  if (!state.ball.known()) {
    return 0;
  }
  const double opponent_kickable =
      rcss::params::PlayerType::from_defaults(model().server()).kickable_area(model().server());
  int nearest = 0;
  const double distance = nearest_opponent(state, state.ball.position, &nearest);
  if (nearest == 0 || distance > kDribbleReach) {
    return 0;
  }
  if (distance <= opponent_kickable) {
    return nearest;
  }
  // Out of his kickable area: his only if he kicked it ahead of him.
  const Eigen::Vector2d ahead =
      state.ball.position - state.opponents[static_cast<std::size_t>(nearest - 1)].position;
  return state.ball.velocity.norm() >= kRollingSpeed && state.ball.velocity.dot(ahead) > 0.0 ? nearest
                                                                                              : 0;
}

Eigen::Vector2d BlockBallHolder::target(const State& state) const {
  // The holder is taken to run at our goal centre (the shot line) at a
  // dribble's pace: a course from his seen velocity jumped with each of his
  // kicks, and the robot turned after it cycle after cycle.
  const Eigen::Vector2d to_goal = our_goal() - state.ball.position;
  const Eigen::Vector2d run =
      to_goal.norm() > 1e-9 ? Eigen::Vector2d(to_goal.normalized() * kDribblePace) : Eigen::Vector2d::Zero();
  // The first point of his run we reach in time; when none is, the one we
  // miss by the fewest cycles (the way across his line, not behind him).
  Eigen::Vector2d best = state.ball.position;
  int best_deficit = 0;
  for (int lead = 0; lead <= kMaxLead; ++lead) {
    const Eigen::Vector2d ahead = state.ball.position + run * lead;
    const int deficit = model().cycles_to_reach(state, spot(ahead), kTolerance) - lead;
    if (lead == 0 || deficit < best_deficit) {
      best = ahead;
      best_deficit = deficit;
    }
    if (deficit <= 0 || (ahead - our_goal()).norm() <= kNearestBlock) {
      break;
    }
  }
  return spot(best);
}

Vote BlockBallHolder::do_gen_action(const State& state) {
  if (model().kickable(state)) {
    return {};
  }
  const int holder = this->holder(state);
  if (holder == 0) {
    return {};
  }
  const double utility = state.ball.position.x() < 0.0 ? 0.8 : 0.7;
  const Eigen::Vector2d at = target(state);
  const double aim = std::max(kTolerance, kAimPart * (at - state.self().position).norm());
  if (const auto command = model().go_to(state, at, aim, model().server().max_dash_power)) {
    return body_vote(*command, utility);
  }
  const double off = model().relative_angle(state, state.ball.position);
  if (std::fabs(off) <= kFaceTolerance) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, off)}, utility);
}

}  // namespace hamr::agent::controller::behaviors
