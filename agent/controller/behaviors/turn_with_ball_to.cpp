#include "agent/controller/behaviors/turn_with_ball_to.hpp"

#include "rcss/geometry/angles.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kTurnWithBallUtility = 0.2;
constexpr double kFacedDeg = 10.0;
constexpr double kBallInFrontDeg = 30.0;
// Where the ball is parked, as a share of the kickable area.
constexpr double kParkFraction = 0.6;

}  // namespace

Vote TurnWithBallTo::do_gen_action(const State& state) {
  if (!direction_ || !model().kickable(state)) {
    return {};
  }
  const double turn = geo::normalize_deg(*direction_ - state.self_body_deg);
  if (std::fabs(turn) <= kFacedDeg) {
    return {};
  }
  const double ball_dir = geo::rad_to_deg(geo::angle_of(state.ball.position - state.self().position));
  if (std::fabs(geo::normalize_deg(ball_dir - *direction_)) <= kBallInFrontDeg) {
    return body_vote(rcss::commands::Turn{model().turn_moment(state, turn)}, kTurnWithBallUtility);
  }
  const Eigen::Vector2d spot =
      state.self().position + state.self_velocity +
      geo::polar(kParkFraction * model().kickable_area(), geo::deg_to_rad(*direction_));
  const auto plan = model().kick_for_velocity(state, spot - state.ball.position);
  if (!plan) {
    return {};
  }
  return body_vote(plan->kick, kTurnWithBallUtility);
}

}  // namespace hamr::agent::controller::behaviors
