#include "agent/controller/behaviors/defend_goal_line.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

Eigen::Vector2d DefendGoalLine::spot(const State& state) const {
  const double half = model().server().goal_width / 2.0 - 0.5;
  const double y = std::clamp(state.ball.position.y() * half / rcss::geometry::kPitchHalfWidth * 2.0,
                              -half, half);
  return {our_goal().x() + 1.0, y};
}

Vote DefendGoalLine::do_gen_action(const State& state) {
  if (!state.self_goalie || !state.ball.known()) {
    return {};
  }
  const auto command = model().go_to(state, spot(state), 0.5, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, 0.45);
}

}  // namespace hamr::agent::controller::behaviors
