#include "agent/controller/behaviors/interception.hpp"

#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// A ball slower than this has stopped for any chaser's purpose.
constexpr double kStoppedSpeed = 0.01;
// Past the touch lines and goal lines by this much the ball is out of play.
constexpr double kOutMargin = 5.0;
// An estimate this many cycles old lets its player be this much nearer.
constexpr int kMaxHeadStart = 3;
// A goalie learns of a shot from the next see at the earliest: it is
// raced with this many cycles less.
constexpr int kShotReaction = 1;
// Estimates older than this (cycles) are not raced against. A player out
// of sight has not left the pitch: with 15, passes and clearances went
// where opponents had been seen 16-40 cycles before, and HELIOS base won
// 4263 loose balls in 12 games against 3712 with 40.
constexpr int kMaxAge = 40;
// Without a goalie marker, the opponent nearest their goal within this
// distance is taken for their goalie.
constexpr double kGoalieArea = 16.0;

}  // namespace

BallPath::BallPath(const rcss::params::ServerParams& server, const Eigen::Vector2d& position,
                   const Eigen::Vector2d& velocity, int horizon)
    : horizon_(std::max(0, horizon)) {
  points_.reserve(static_cast<std::size_t>(horizon_) + 1);
  Eigen::Vector2d p = position;
  Eigen::Vector2d v = velocity;
  points_.push_back(p);
  const double max_x = geo::kPitchHalfLength + kOutMargin;
  const double max_y = geo::kPitchHalfWidth + kOutMargin;
  for (int k = 1; k <= horizon_; ++k) {
    if (v.norm() < kStoppedSpeed || std::fabs(p.x()) > max_x || std::fabs(p.y()) > max_y) {
      break;
    }
    p += v;
    v *= server.ball_decay;
    points_.push_back(p);
  }
}

const Eigen::Vector2d& BallPath::at(int cycle) const {
  const auto index = static_cast<std::size_t>(std::clamp(cycle, 0, horizon_));
  return points_[std::min(index, points_.size() - 1)];
}

double dash_distance(const rcss::params::ServerParams& server, const rcss::params::PlayerType& type,
                     int dashes, double rate) {
  const double accel =
      std::min(server.max_dash_power * type.dash_power_rate * type.effort_max * rate,
               server.player_accel_max);
  double speed = 0.0;
  double covered = 0.0;
  for (int n = 0; n < dashes; ++n) {
    speed = std::min(speed + accel, type.player_speed_max);
    covered += speed;
    speed *= type.player_decay;
  }
  return covered;
}

namespace {

// Turns needed to face a point `off` radians away at `speed`.
int turns_needed(const rcss::params::ServerParams& server, const rcss::params::PlayerType& type,
                 double off, double speed) {
  int turns = 0;
  double remaining = std::fabs(off);
  while (remaining > 1e-9 && turns < 4) {
    remaining -= geo::deg_to_rad(server.maxmoment) / (1.0 + type.inertia_moment * speed);
    speed *= type.player_decay;
    ++turns;
  }
  return turns;
}

}  // namespace

std::optional<int> first_reach_cycle(const rcss::params::ServerParams& server,
                                     const Chaser& chaser, const BallPath& path, int last_cycle) {
  // dash_reach[n]: distance covered by n dashes from rest (grown lazily; a
  // race's horizon fits in place).
  boost::container::small_vector<double, 64> dash_reach{0.0};
  const double accel =
      std::min(server.max_dash_power * chaser.type.dash_power_rate * chaser.type.effort_max,
               server.player_accel_max);
  double dash_speed = 0.0;
  Eigen::Vector2d drift = chaser.position;
  Eigen::Vector2d velocity = chaser.velocity;
  const int last = std::min(path.horizon(), last_cycle);
  for (int k = 0; k <= last; ++k) {
    if (k > 0) {
      drift += velocity;
      velocity *= chaser.type.player_decay;
    }
    const Eigen::Vector2d to_ball = path.at(k) - drift;
    const double distance = to_ball.norm();
    if (distance <= chaser.reach) {
      return k;
    }
    const int budget = k + chaser.head_start;
    while (static_cast<int>(dash_reach.size()) <= budget) {
      dash_speed = std::min(dash_speed + accel, chaser.type.player_speed_max);
      dash_reach.push_back(dash_reach.back() + dash_speed);
      dash_speed *= chaser.type.player_decay;
    }
    // Out of reach even without a turn: the facing need not be looked at.
    if (distance - chaser.reach > dash_reach[static_cast<std::size_t>(budget)]) {
      continue;
    }
    int turns = 0;
    if (chaser.body_deg) {
      const double off = std::fabs(
          geo::normalize_rad(geo::angle_of(to_ball) - geo::deg_to_rad(*chaser.body_deg)));
      if (off > std::asin(std::min(1.0, chaser.reach / distance))) {
        turns = turns_needed(server, chaser.type, off - std::asin(chaser.reach / distance),
                             chaser.velocity.norm());
      }
    }
    const int dashes = budget - turns;
    if (dashes <= 0) {
      continue;
    }
    if (distance - chaser.reach <= dash_reach[static_cast<std::size_t>(dashes)]) {
      return k;
    }
  }
  return std::nullopt;
}

Chaser chaser_for(const rcss::params::ServerParams& server, const world::PlayerEstimate& player,
                  int now, const rcss::params::PlayerType& type, double reach_bonus,
                  int extra_cycles) {
  Chaser chaser;
  chaser.position = player.position;
  chaser.velocity = player.velocity;
  chaser.body_deg = player.body_deg;
  chaser.type = type;
  chaser.reach = type.kickable_area(server) + reach_bonus;
  chaser.head_start = std::clamp(now - player.seen_cycle, 0, kMaxHeadStart) + extra_cycles;
  return chaser;
}

std::optional<int> first_opponent_cycle(const rcss::params::ServerParams& server,
                                        const State& state, const BallPath& path, int last_cycle,
                                        bool goalie_catches, int extra_cycles) {
  const auto type = rcss::params::PlayerType::from_defaults(server);
  const int goalie = their_goalie(state);
  const double catch_reach = std::hypot(server.catchable_area_l, server.catchable_area_w / 2.0);
  std::optional<int> first;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& opponent = state.opponents[static_cast<std::size_t>(unum - 1)];
    if (!opponent.known() || state.cycle - opponent.seen_cycle > kMaxAge) {
      continue;
    }
    const bool catching = goalie_catches && unum == goalie;
    Chaser chaser = chaser_for(server, opponent, state.cycle, type, 0.0,
                               extra_cycles - (catching ? kShotReaction : 0));
    if (catching) {
      chaser.reach = std::max(chaser.reach, catch_reach);
    }
    const int limit = first ? std::min(last_cycle, *first - 1) : last_cycle;
    if (const auto cycle = first_reach_cycle(server, chaser, path, limit)) {
      first = cycle;
    }
  }
  for (const auto& opponent : state.unknown_opponents) {
    if (state.cycle - opponent.seen_cycle > kMaxAge) {
      continue;
    }
    const Chaser chaser = chaser_for(server, opponent, state.cycle, type, 0.0, extra_cycles);
    const int limit = first ? std::min(last_cycle, *first - 1) : last_cycle;
    if (const auto cycle = first_reach_cycle(server, chaser, path, limit)) {
      first = cycle;
    }
  }
  return first;
}

bool rolls_into_our_goal_area(const BallPath& path) {
  for (int k = 0; k <= path.horizon(); ++k) {
    const Eigen::Vector2d& at = path.at(k);
    if (at.x() < -geo::kPitchHalfLength + geo::kGoalAreaLength &&
        std::fabs(at.y()) < geo::kGoalAreaWidth / 2.0) {
      return true;
    }
  }
  return false;
}

int their_goalie(const State& state) {
  int nearest = 0;
  double best = kGoalieArea;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& opponent = state.opponents[static_cast<std::size_t>(unum - 1)];
    if (!opponent.known()) {
      continue;
    }
    if (opponent.goalie) {
      return unum;
    }
    const double distance = (opponent.position - Eigen::Vector2d(geo::kPitchHalfLength, 0.0)).norm();
    if (distance < best) {
      best = distance;
      nearest = unum;
    }
  }
  return nearest;
}

}  // namespace hamr::agent::controller::behaviors
