#include "agent/controller/behaviors/outplay_opponent.hpp"

#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

Vote OutplayOpponent::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const Eigen::Vector2d from = state.ball.position;
  int unum = 0;
  const double distance = nearest_opponent(state, from, &unum);
  if (unum == 0 || distance > 5.0) {
    return {};
  }
  const Eigen::Vector2d opponent = state.opponents[static_cast<std::size_t>(unum - 1)].position;
  const double goal_dir = geo::angle_of(their_goal() - from);
  const double off = geo::normalize_rad(geo::angle_of(opponent - from) - goal_dir);
  if (std::fabs(off) > geo::deg_to_rad(60.0)) {
    return {};
  }
  const Eigen::Vector2d ahead = geo::polar(1.0, goal_dir);
  const Eigen::Vector2d side(-ahead.y(), ahead.x());
  double best_clearance = -1.0;
  Eigen::Vector2d best = from;
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector2d spot = opponent + 4.0 * ahead + sign * 3.0 * side;
    if (!geo::in_pitch(spot, -1.0)) {
      continue;
    }
    const double clearance = nearest_opponent(state, spot);
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = spot;
    }
  }
  if (best_clearance < 1.5) {
    return {};
  }
  return kick_vote(model(), state, best, 0.6, best_clearance >= 3.0 ? 0.55 : 0.3);
}

}  // namespace hamr::agent::controller::behaviors
