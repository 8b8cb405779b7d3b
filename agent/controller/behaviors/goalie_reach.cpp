#include "agent/controller/behaviors/goalie_reach.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// The ball is kept this far inside the catchable rectangle's far end.
constexpr double kCatchInset = 0.02;

}  // namespace

double GoalieReach::catch_reach() const {
  const auto& server = model_->server();
  const double length = server.catchable_area_l * model_->type().catchable_area_l_stretch;
  return std::hypot(length, server.catchable_area_w / 2.0);
}

double GoalieReach::catch_direction(const Eigen::Vector2d& relative) const {
  const auto& server = model_->server();
  const double length = server.catchable_area_l * model_->type().catchable_area_l_stretch;
  const double distance = relative.norm();
  double direction = geo::rad_to_deg(geo::angle_of(relative));
  if (distance > length - kCatchInset) {
    // Turn the rectangle so that the ball lies at its far end: off its axis
    // by acos(l/d), at most the half width.
    const double along = std::max(length - kCatchInset, 1e-6);
    const double off = std::acos(std::min(1.0, along / distance));
    const double widest = std::asin(std::min(1.0, server.catchable_area_w / 2.0 / distance));
    direction -= geo::rad_to_deg(std::min(off, widest));
  }
  return std::clamp(geo::normalize_deg(direction), server.min_catch_angle, server.max_catch_angle);
}

bool GoalieReach::can_catch(const Eigen::Vector2d& relative, double margin) const {
  const auto& server = model_->server();
  const double length = server.catchable_area_l * model_->type().catchable_area_l_stretch;
  const double direction = geo::deg_to_rad(catch_direction(relative));
  const double c = std::cos(-direction);
  const double s = std::sin(-direction);
  const Eigen::Vector2d in_frame(c * relative.x() - s * relative.y(), s * relative.x() + c * relative.y());
  return in_frame.x() >= 0.0 && in_frame.x() <= length - margin &&
         std::fabs(in_frame.y()) <= server.catchable_area_w / 2.0 - margin;
}

double GoalieReach::dash_rate(double direction_deg) const {
  const auto& server = model_->server();
  const double off = std::fabs(geo::normalize_deg(direction_deg));
  const double rate =
      off > 90.0 ? server.back_dash_rate -
                       (server.back_dash_rate - server.side_dash_rate) * (1.0 - (off - 90.0) / 90.0)
                 : server.side_dash_rate + (1.0 - server.side_dash_rate) * (1.0 - off / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

double GoalieReach::dash_direction(double direction_deg) const {
  const auto& server = model_->server();
  double direction =
      std::clamp(geo::normalize_deg(direction_deg), server.min_dash_angle, server.max_dash_angle);
  if (server.dash_angle_step > 1e-10) {
    direction = server.dash_angle_step * std::rint(direction / server.dash_angle_step);
  }
  return direction;
}

double GoalieReach::dash_distance(double rate, int dashes) const {
  return behaviors::dash_distance(model_->server(), model_->type(), dashes, rate);
}

double GoalieReach::effort(const State& state) const {
  return state.self_effort > 0.0 ? state.self_effort : model_->type().effort_max;
}

Eigen::Vector2d GoalieReach::after_dashes(const State& state, const Eigen::Vector2d& target,
                                          int cycles) const {
  const auto& type = model_->type();
  Eigen::Vector2d position = state.self().position;
  Eigen::Vector2d velocity = state.self_velocity;
  const Eigen::Vector2d to_target = target - position;
  if (to_target.norm() < 1e-9) {
    for (int i = 0; i < cycles; ++i) {
      position += velocity;
      velocity *= type.player_decay;
    }
    return position;
  }
  const double direction = dash_direction(model_->relative_angle(state, target));
  const double accel = model_->server().max_dash_power * type.dash_power_rate * effort(state) *
                       dash_rate(direction);
  const Eigen::Vector2d push =
      geo::polar(accel, geo::deg_to_rad(state.self_body_deg + direction));
  for (int i = 0; i < cycles; ++i) {
    velocity += push;
    if (velocity.norm() > type.player_speed_max) {
      velocity *= type.player_speed_max / velocity.norm();
    }
    position += velocity;
    velocity *= type.player_decay;
  }
  return position;
}

bool GoalieReach::reaches(const State& state, const Eigen::Vector2d& target, int cycles,
                          double reach) const {
  const Eigen::Vector2d offset = target - after_dashes(state, target, cycles);
  if (offset.norm() > reach) {
    return false;
  }
  const Eigen::Vector2d relative = geo::polar(
      offset.norm(), geo::angle_of(offset) - geo::deg_to_rad(state.self_body_deg));
  return can_catch(relative, std::max(0.0, catch_reach() - reach) / 2.0);
}

rcss::commands::Dash GoalieReach::dash_at(const State& state, const Eigen::Vector2d& target) const {
  const auto& server = model_->server();
  const auto& type = model_->type();
  const Eigen::Vector2d to_target = target - state.self().position;
  const double direction = dash_direction(model_->relative_angle(state, target));
  const double distance = to_target.norm();
  const double rate = dash_rate(direction);
  if (distance < 1e-9 || rate < 1e-9) {
    return rcss::commands::Dash{0.0, direction};
  }
  // The speed towards the target next cycle should not exceed the distance.
  const double toward = state.self_velocity.dot(to_target / distance);
  const double wanted = std::min(distance, type.player_speed_max) - toward;
  const double power =
      std::clamp(wanted / (type.dash_power_rate * effort(state) * rate), 0.0, server.max_dash_power);
  return rcss::commands::Dash{power, direction};
}

}  // namespace hamr::agent::controller::behaviors
