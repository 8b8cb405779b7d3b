#include "agent/controller/behaviors/situation.hpp"

#include "rcss/geometry/field.hpp"
#include "rcss/play_mode.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

ModeOwner mode_owner(const State& state) {
  const auto named = rcss::mode_side(state.play_mode);
  // A decided penalty kick leaves no restart to own yet.
  if (!named || named->role == rcss::ModeRole::Kicker) {
    return ModeOwner::None;
  }
  // Set plays name the taker; infringements the offender and goals the
  // scorer, whose opponents restart.
  const bool taker = named->role == rcss::ModeRole::Taker;
  const bool ours = (named->side == state.side) == taker;
  return ours ? ModeOwner::Us : ModeOwner::Them;
}

Eigen::Vector2d their_goal() { return {rcss::geometry::kPitchHalfLength, 0.0}; }

Eigen::Vector2d our_goal() { return {-rcss::geometry::kPitchHalfLength, 0.0}; }

double lane_clearance(const State& state, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      double far) {
  const Eigen::Vector2d lane = to - from;
  const double length2 = lane.squaredNorm();
  double best = far;
  for (const auto& opponent : state.opponents) {
    if (!opponent.known()) {
      continue;
    }
    const double t =
        length2 > 0.0 ? std::clamp((opponent.position - from).dot(lane) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (opponent.position - (from + t * lane)).norm());
  }
  return best;
}

double nearest_opponent(const State& state, const Eigen::Vector2d& point, int* unum, double far) {
  double best = far;
  int best_unum = 0;
  for (int i = 0; i < State::kTeamSize; ++i) {
    const auto& opponent = state.opponents[static_cast<std::size_t>(i)];
    if (opponent.known() && (opponent.position - point).norm() < best) {
      best = (opponent.position - point).norm();
      best_unum = i + 1;
    }
  }
  if (unum != nullptr) {
    *unum = best_unum;
  }
  return best;
}

double offside_line(const State& state) {
  double deepest = 0.0;
  double second = 0.0;
  for (const auto& opponent : state.opponents) {
    if (!opponent.known()) {
      continue;
    }
    const double x = opponent.position.x();
    if (x > deepest) {
      second = deepest;
      deepest = x;
    } else if (x > second) {
      second = x;
    }
  }
  const double ball = state.ball.known() ? state.ball.position.x() : 0.0;
  return std::max({second, ball, 0.0});
}

double ramp(double value, double lo, double hi) {
  if (hi <= lo) {
    return value >= hi ? 1.0 : 0.0;
  }
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace hamr::agent::controller::behaviors
