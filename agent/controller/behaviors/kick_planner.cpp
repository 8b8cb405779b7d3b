#include "agent/controller/behaviors/kick_planner.hpp"

#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr std::array<double, 3> kRingShares = {0.3, 0.55, 0.8};
constexpr int kDirections = 24;
constexpr double kReachTolerance = 0.01;
// Two kicks are worth a cycle only if they add this much speed.
constexpr double kWorthASecondKick = 0.2;

// The largest speed t along unit `direction` with |t·direction − velocity| ≤
// accel, capped at `speed_max` (the server scales a faster ball down along
// its own direction); nothing when the line is out of reach.
std::optional<double> max_along(const Eigen::Vector2d& velocity, double accel,
                                const Eigen::Vector2d& direction, double speed_max) {
  const double along = velocity.dot(direction);
  const double across2 = velocity.squaredNorm() - along * along;
  const double slack = accel * accel - across2;
  if (slack < 0.0) {
    return std::nullopt;
  }
  const double high = along + std::sqrt(slack);
  if (high <= 0.0) {
    return std::nullopt;
  }
  return std::min(high, speed_max);
}

// The kick (command and resulting ball velocity) that turns the ball's
// `velocity` into `wanted`, with the given kick rate.
rcss::commands::Kick kick_command(const Eigen::Vector2d& velocity, const Eigen::Vector2d& wanted,
                                  double rate, double body_deg) {
  const Eigen::Vector2d accel = wanted - velocity;
  rcss::commands::Kick kick;
  kick.power = accel.norm() / rate;
  kick.direction = geo::normalize_deg(geo::rad_to_deg(geo::angle_of(accel)) - body_deg);
  return kick;
}

}  // namespace

KickPlanner::KickPlanner(const BodyModel& model, const State& state)
    : model_(&model),
      state_(&state),
      rate_(model.kick_rate(state)),
      max_accel_now_(std::min(model.server().maxpower * rate_, model.server().ball_accel_max)),
      self_next_(state.self().position + state.self_velocity),
      self_after_(self_next_ + state.self_velocity * model.type().player_decay),
      touching_(model.type().player_size + model.server().ball_size) {}

const std::vector<KickPlanner::Spot>& KickPlanner::spots() const {
  if (spots_) {
    return *spots_;
  }
  const State& state = *state_;
  const auto& server = model_->server();
  const auto& type = model_->type();
  const Eigen::Vector2d ball = state.ball.position;
  const double body = state.self_body_deg;
  const auto other = rcss::params::PlayerType::from_defaults(server);
  const double danger = other.kickable_area(server) + other.player_speed_max;
  spots_.emplace();
  spots_->reserve(kRingShares.size() * kDirections);
  for (const double share : kRingShares) {
    const double radius = touching_ + share * type.kickable_margin;
    const double dist_rate = 0.25 * share;
    for (int i = 0; i < kDirections; ++i) {
      const double relative = -180.0 + 360.0 * i / kDirections;
      const double spot_rate =
          type.kick_power_rate * (1.0 - 0.25 * std::fabs(relative) / 180.0 - dist_rate);
      const Eigen::Vector2d spot =
          self_next_ + geo::polar(radius, geo::deg_to_rad(body + relative));
      const Eigen::Vector2d first = spot - ball;
      if (first.norm() > server.ball_speed_max ||
          (first - state.ball.velocity).norm() > max_accel_now_) {
        continue;
      }
      const bool contested =
          std::any_of(state.opponents.begin(), state.opponents.end(), [&](const auto& opponent) {
            return opponent.known() && (opponent.position - spot).norm() < danger;
          });
      if (contested) {
        continue;
      }
      spots_->push_back(Spot{spot, first, first * server.ball_decay,
                             std::min(server.maxpower * spot_rate, server.ball_accel_max)});
    }
  }
  return *spots_;
}

std::optional<KickSequence> KickPlanner::plan(const Eigen::Vector2d& velocity,
                                              int max_steps) const {
  if (rate_ <= 0.0) {
    return std::nullopt;
  }
  const State& state = *state_;
  const double speed_max = model_->server().ball_speed_max;
  const double wanted_speed = std::min(velocity.norm(), speed_max);
  const Eigen::Vector2d direction =
      velocity.norm() > 1e-9 ? Eigen::Vector2d(velocity.normalized()) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d wanted = direction * wanted_speed;
  const Eigen::Vector2d ball = state.ball.position;
  const Eigen::Vector2d ball_velocity = state.ball.velocity;
  const double body = state.self_body_deg;

  // One kick.
  KickSequence best;
  best.steps = 1;
  double best_speed = -1.0;
  if ((wanted - ball_velocity).norm() <= max_accel_now_ &&
      (ball + wanted - self_next_).norm() > touching_) {
    best.kick = kick_command(ball_velocity, wanted, rate_, body);
    best.final_velocity = wanted;
    best.reaches = true;
    return best;
  }
  if (const auto speed = max_along(ball_velocity, max_accel_now_, direction, speed_max)) {
    best_speed = *speed;
    best.kick = kick_command(ball_velocity, direction * *speed, rate_, body);
    best.final_velocity = direction * *speed;
  } else {
    // The ball's own motion is too strong to put on the line: the nearest
    // one kick gets (kick_for_velocity cuts the acceleration).
    const auto cut = model_->kick_for_velocity(state, wanted);
    best.kick = cut->kick;
    best.final_velocity = cut->ball_velocity;
    best_speed = std::max(0.0, cut->ball_velocity.dot(direction));
  }
  if (max_steps < 2) {
    return best;
  }

  // Two kicks: first to a spot around our next position, then away.
  const Spot* chosen = nullptr;
  double two_speed = -1.0;
  double two_reserve = -1.0;
  for (const Spot& spot : spots()) {
    double speed = 0.0;
    double reserve = -1.0;
    if ((wanted - spot.rolling).norm() <= spot.accel) {
      speed = wanted_speed;
      reserve = spot.accel - (wanted - spot.rolling).norm();
    } else if (const auto along = max_along(spot.rolling, spot.accel, direction, speed_max)) {
      speed = *along;
    } else {
      continue;
    }
    if ((spot.position + direction * speed - self_after_).norm() <= touching_) {
      continue;
    }
    const bool better = speed > two_speed + 1e-9 ||
                        (std::fabs(speed - two_speed) <= 1e-9 && reserve > two_reserve);
    if (better) {
      two_speed = speed;
      two_reserve = reserve;
      chosen = &spot;
    }
  }
  const bool two_reaches = std::fabs(two_speed - wanted_speed) <= kReachTolerance;
  if (chosen && (two_reaches || two_speed >= best_speed + kWorthASecondKick)) {
    KickSequence two;
    two.steps = 2;
    two.kick = kick_command(ball_velocity, chosen->first, rate_, body);
    two.final_velocity = direction * two_speed;
    two.reaches = two_reaches;
    return two;
  }
  best.reaches = std::fabs(best_speed - wanted_speed) <= kReachTolerance;
  return best;
}

}  // namespace hamr::agent::controller::behaviors
