#include "agent/controller/behaviors/clear_ball.hpp"

#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kOurThird = -geo::kPitchLength / 6.0;
constexpr double kPressure = 4.0;

}  // namespace

Eigen::Vector2d ClearBall::target(const Eigen::Vector2d& from) {
  const double x = std::min(from.x() + 30.0, geo::kPitchHalfLength - 5.0);
  const double y = (from.y() < 0.0 ? -1.0 : 1.0) * (geo::kPitchHalfWidth - 8.0);
  return {x, y};
}

Vote ClearBall::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const Eigen::Vector2d from = state.ball.position;
  const double pressure = nearest_opponent(state, from);
  double utility = 0.1;
  if (from.x() < kOurThird) {
    utility = pressure < kPressure ? 0.8 : 0.6;
  } else if (from.x() < 0.0) {
    utility = 0.15 + 0.4 * ramp(kPressure - pressure, 0.0, 3.0);
  }
  return kick_vote(model(), state, target(from), model().server().ball_speed_max, utility);
}

}  // namespace hamr::agent::controller::behaviors
