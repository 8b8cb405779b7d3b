#include "agent/controller/behaviors/kick_ball_close_to_body.hpp"

#include "rcss/geometry/angles.hpp"

#include <utility>

namespace hamr::agent::controller::behaviors {

KickBallCloseToBody::KickBallCloseToBody(std::string name, const BodyModel& model, double angle,
                                         double fraction)
    : SoccerBehavior(std::move(name), model), angle_(angle), fraction_(fraction) {}

Eigen::Vector2d KickBallCloseToBody::spot(const State& state) const {
  namespace geo = rcss::geometry;
  return state.self().position + state.self_velocity +
         geo::polar(fraction_ * model().kickable_area(),
                    geo::deg_to_rad(state.self_body_deg + angle_));
}

Vote KickBallCloseToBody::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const Eigen::Vector2d target = spot(state);
  const Eigen::Vector2d velocity = target - state.ball.position;
  if ((state.ball.position + state.ball.velocity - target).norm() < 0.1) {
    return {};
  }
  const auto plan = model().kick_for_velocity(state, velocity);
  if (!plan) {
    return {};
  }
  return body_vote(plan->kick, 0.15);
}

}  // namespace hamr::agent::controller::behaviors
