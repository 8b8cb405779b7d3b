#include "agent/controller/behaviors/tackle.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

double Tackle::success_probability(const State& state) const {
  if (!state.ball.known()) {
    return 0.0;
  }
  const auto& server = model().server();
  const Eigen::Vector2d rel = state.ball.position - state.self().position;
  const double body = geo::deg_to_rad(state.self_body_deg);
  const double x = rel.x() * std::cos(-body) - rel.y() * std::sin(-body);
  const double y = rel.x() * std::sin(-body) + rel.y() * std::cos(-body);
  const double reach = x > 0.0 ? server.tackle_dist : server.tackle_back_dist;
  if (std::fabs(reach) <= 1.0e-5) {
    return 0.0;
  }
  const double fail = std::pow(std::fabs(x) / reach, server.tackle_exponent) +
                      std::pow(std::fabs(y) / server.tackle_width, server.tackle_exponent);
  return fail < 1.0 ? 1.0 - fail : 0.0;
}

Vote Tackle::do_gen_action(const State& state) {
  if (!state.ball.known() || model().kickable(state)) {
    return {};
  }
  const double opponent_kickable =
      rcss::params::PlayerType::from_defaults(model().server()).kickable_area(model().server());
  if (nearest_opponent(state, state.ball.position) > opponent_kickable) {
    return {};
  }
  const double p = success_probability(state);
  if (p < 0.5) {
    return {};
  }
  return body_vote(rcss::commands::Tackle{model().relative_angle(state, their_goal()), std::nullopt},
                   0.85 * p);
}

}  // namespace hamr::agent::controller::behaviors
