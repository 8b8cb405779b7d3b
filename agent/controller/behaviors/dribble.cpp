#include "agent/controller/behaviors/dribble.hpp"

#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kLane = 8.0;
constexpr double kEndSpeed = 0.5;

}  // namespace

Dribble::Dribble(std::string name, const BodyModel& model, double length)
    : SoccerBehavior(std::move(name), model), length_(length) {}

Vote Dribble::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const Eigen::Vector2d from = state.ball.position;
  const double goal_dir = geo::angle_of(their_goal() - from);
  constexpr std::array<double, 5> kOffsets = {0.0, -30.0, 30.0, -60.0, 60.0};
  double best_utility = 0.0;
  Eigen::Vector2d best_target = from;
  for (const double offset : kOffsets) {
    const double dir = goal_dir + geo::deg_to_rad(offset);
    const Eigen::Vector2d target = from + geo::polar(length_, dir);
    if (!geo::in_pitch(target, -1.0)) {
      continue;
    }
    const double lane = lane_clearance(state, from, from + geo::polar(kLane, dir));
    const double utility = 0.35 + 0.35 * ramp(lane, 1.0, 5.0) - 0.05 * std::fabs(offset) / 30.0;
    if (utility > best_utility) {
      best_utility = utility;
      best_target = target;
    }
  }
  if (best_utility <= 0.0) {
    return {};
  }
  return kick_vote(model(), state, best_target, kEndSpeed, best_utility);
}

}  // namespace hamr::agent::controller::behaviors
