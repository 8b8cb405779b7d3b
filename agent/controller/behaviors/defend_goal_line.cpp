#include "agent/controller/behaviors/defend_goal_line.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

namespace {

// Out from the goal centre towards the ball: this share of the ball's
// distance, between these bounds (metres).
constexpr double kOutShare = 0.15;
constexpr double kLeastOut = 1.0;
constexpr double kMostOut = 5.0;

}  // namespace

Eigen::Vector2d DefendGoalLine::spot(const State& state) const {
  const Eigen::Vector2d goal = our_goal();
  const Eigen::Vector2d to_ball = state.ball.position - goal;
  const double distance = to_ball.norm();
  const double out = std::clamp(kOutShare * distance, kLeastOut, kMostOut);
  Eigen::Vector2d at = distance > 1e-6 ? Eigen::Vector2d(goal + to_ball / distance * out)
                                       : Eigen::Vector2d(goal.x() + kLeastOut, 0.0);
  const double half = model().server().goal_width / 2.0 - 0.5;
  at.x() = std::max(at.x(), goal.x() + kLeastOut);
  at.y() = std::clamp(at.y(), -half, half);
  return at;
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
