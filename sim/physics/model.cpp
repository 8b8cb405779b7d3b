#include "sim/physics/model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hamr::sim::physics::model {

double normalize_angle(double radians) {
  if (std::fabs(radians) > 2.0 * kPi) {
    radians = std::fmod(radians, 2.0 * kPi);
  }
  while (radians > kPi) radians -= 2.0 * kPi;
  while (radians < -kPi) radians += 2.0 * kPi;
  return radians;
}

Eigen::Vector2d polar(double length, double radians) {
  return {length * std::cos(radians), length * std::sin(radians)};
}

double dash_direction_rate(const rcss::params::ServerParams& params, double direction_deg) {
  const double abs_dir = std::fabs(direction_deg);
  const double rate =
      abs_dir > 90.0
          ? params.back_dash_rate -
                (params.back_dash_rate - params.side_dash_rate) * (1.0 - (abs_dir - 90.0) / 90.0)
          : params.side_dash_rate + (1.0 - params.side_dash_rate) * (1.0 - abs_dir / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

double clamp_dash_power(const rcss::params::ServerParams& params, double power) {
  return std::clamp(power, params.min_dash_power, params.max_dash_power);
}

double clamp_dash_direction(const rcss::params::ServerParams& params, double direction_deg) {
  double dir = std::clamp(direction_deg, params.min_dash_angle, params.max_dash_angle);
  if (params.dash_angle_step > 1.0e-10) {
    dir = params.dash_angle_step * std::rint(dir / params.dash_angle_step);
  }
  return dir;
}

double turn_angle(const rcss::params::ServerParams& params,
                  const rcss::params::PlayerType& type, double moment_deg, double speed) {
  const double moment = std::clamp(moment_deg, params.minmoment, params.maxmoment) * kDegToRad;
  return moment / (1.0 + type.inertia_moment * speed);
}

double kick_effective_power(const rcss::params::PlayerType& type, double power, double dir_diff,
                            double dist_ball) {
  return power * type.kick_power_rate *
         (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / type.kickable_margin);
}

double kick_noise_radius(const rcss::params::ServerParams& params,
                         const rcss::params::PlayerType& type, double power, double dir_diff,
                         double dist_ball, double ball_speed) {
  const double pos_rate = 0.5 + 0.25 * (dir_diff / kPi + dist_ball / type.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (ball_speed / (params.ball_speed_max * params.ball_decay));
  return type.kick_rand * (power / params.maxpower) * (pos_rate + speed_rate);
}

double tackle_failure_probability(const rcss::params::ServerParams& params,
                                  const Eigen::Vector2d& ball_rel, double exponent) {
  const double reach = ball_rel.x() > 0.0 ? params.tackle_dist : params.tackle_back_dist;
  if (std::fabs(reach) <= 1.0e-5) {
    return 1.0;
  }
  return std::pow(std::fabs(ball_rel.x()) / reach, exponent) +
         std::pow(std::fabs(ball_rel.y()) / params.tackle_width, exponent);
}

double tackle_effective_power(const rcss::params::ServerParams& params, double angle,
                              double ball_angle) {
  const double a = std::clamp(angle, -kPi, kPi);
  const double power =
      (params.max_back_tackle_power +
       (params.max_tackle_power - params.max_back_tackle_power) * (1.0 - std::fabs(a) / kPi)) *
      params.tackle_power_rate;
  return power * (1.0 - 0.5 * (std::fabs(ball_angle) / kPi));
}

namespace {

// rcssserver RArea: a rectangle [0, length] × [−w/2, w/2], borders included.
bool in_rectangle(const Eigen::Vector2d& p, double length, double width) {
  return p.x() >= 0.0 && p.x() <= length && std::fabs(p.y()) <= width * 0.5;
}

}  // namespace

bool in_catchable_area(const rcss::params::ServerParams& params,
                       const rcss::params::PlayerType& type, const Eigen::Vector2d& ball_rel) {
  const double delta = params.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  return in_rectangle(ball_rel, params.catchable_area_l + delta, params.catchable_area_w);
}

double catch_probability(const rcss::params::ServerParams& params,
                         const rcss::params::PlayerType& type, const Eigen::Vector2d& ball_rel) {
  const double delta = params.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  const double l_max = params.catchable_area_l + delta;
  const double l_min = params.catchable_area_l - delta;
  if (!in_rectangle(ball_rel, l_max, params.catchable_area_w)) {
    return 0.0;
  }
  if (in_rectangle(ball_rel, l_min, params.catchable_area_w)) {
    return params.catch_probability;
  }
  const double p = params.catch_probability -
                   params.catch_probability * ((ball_rel.x() - l_min) / (l_max - l_min));
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace hamr::sim::physics::model
