#include "agent/controller/behaviors/defend_goal_line.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// Out from the goal centre towards the ball: this share of the ball's
// distance, between these bounds (metres).
constexpr double kOutShare = 0.25;
constexpr double kLeastOut = 1.0;
constexpr double kMostOut = 6.0;
// At its spot the goalie stands side-on to the ball, within this angle,
// so that a shot to either side needs no turn (a forward or a back dash).
constexpr double kStanceSlack = 20.0;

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

double DefendGoalLine::stance_deg(const State& state) const {
  const double to_ball =
      geo::rad_to_deg(geo::angle_of(state.ball.position - state.self().position));
  // Of the two directions square to the ball, the one nearer the body.
  const double left = geo::normalize_deg(to_ball + 90.0);
  const double right = geo::normalize_deg(to_ball - 90.0);
  return std::fabs(geo::normalize_deg(left - state.self_body_deg)) <=
                 std::fabs(geo::normalize_deg(right - state.self_body_deg))
             ? left
             : right;
}

Vote DefendGoalLine::do_gen_action(const State& state) {
  if (!state.self_goalie || !state.ball.known()) {
    return {};
  }
  if (auto command = model().go_to(state, spot(state), 0.5, model().server().max_dash_power)) {
    return body_vote(*command, 0.45);
  }
  const double stance = stance_deg(state);
  const double off = geo::normalize_deg(stance - state.self_body_deg);
  if (std::fabs(off) <= kStanceSlack) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, off)}, 0.45);
}

}  // namespace hamr::agent::controller::behaviors
