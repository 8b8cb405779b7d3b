#include "agent/controller/behaviors/kick_to.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <array>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kIncompleteKick = 0.7;
// Sideways ball speed (per cycle) beyond which a kick is off line.
constexpr double kOffLine = 0.1;
// Aim this far inside the posts.
constexpr double kPostMargin = 0.8;

}  // namespace

Vote kick_vote(const BodyModel& model, const State& state, const Eigen::Vector2d& target,
               double end_speed, double utility) {
  if (!model.kickable(state)) {
    return {};
  }
  const Eigen::Vector2d line = target - state.ball.position;
  const double distance = line.norm();
  const Eigen::Vector2d velocity =
      distance > 0.0 ? Eigen::Vector2d(line / distance * model.first_speed(distance, end_speed))
                     : Eigen::Vector2d::Zero();
  const auto plan = model.kick_for_velocity(state, velocity);
  if (!plan) {
    return {};
  }
  // The kick serves if the ball leaves on the line to the target fast
  // enough to roll there, even when the asked-for speed was cut.
  bool serves = distance <= 0.0;
  if (!serves) {
    const Eigen::Vector2d direction = line / distance;
    const double along = plan->ball_velocity.dot(direction);
    const double across = (plan->ball_velocity - along * direction).norm();
    serves = across < kOffLine && along / (1.0 - model.server().ball_decay) >= distance;
  }
  return body_vote(plan->kick, serves ? utility : kIncompleteKick * utility);
}

void KickTo::set_target(const Eigen::Vector2d& target, double end_speed, double utility) {
  target_ = Target{target, end_speed, utility};
}

std::pair<Eigen::Vector2d, double> KickTo::best_shot(const State& state,
                                                     const rcss::params::ServerParams& server,
                                                     const Eigen::Vector2d& from) {
  const double half = server.goal_width / 2.0 - kPostMargin;
  const std::array<double, 5> ys = {0.0, -half / 2.0, half / 2.0, -half, half};
  std::pair<Eigen::Vector2d, double> best{their_goal(), -1.0};
  for (const double y : ys) {
    const Eigen::Vector2d point(their_goal().x(), y);
    const double clearance = lane_clearance(state, from, point);
    if (clearance > best.second) {
      best = {point, clearance};
    }
  }
  return best;
}

Vote KickTo::do_gen_action(const State& state) {
  if (target_) {
    return kick_vote(model(), state, target_->point, target_->end_speed, target_->utility);
  }
  const auto [point, clearance] = best_shot(state, model().server(), state.ball.position);
  const double distance = (point - state.ball.position).norm();
  const double utility = 0.95 * ramp(clearance, 0.5, 3.0) * (1.0 - ramp(distance, 20.0, 35.0));
  return kick_vote(model(), state, point, model().server().ball_speed_max, utility);
}

}  // namespace hamr::agent::controller::behaviors
