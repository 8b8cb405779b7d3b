#pragma once

#include <Eigen/Core>

#include <numbers>

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

// The closed-form pieces of rcssserver's player model (§5), free of state so
// that tests can check them against the equations. Angles are radians unless
// a name says degrees.
namespace hamr::sim::physics::model {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;

// Normalises an angle to [−π, π].
double normalize_angle(double radians);

// Unit vector scaled to `length` in direction `radians`.
Eigen::Vector2d polar(double length, double radians);

// Dash direction rate r(D) for a dash direction relative to the body in
// degrees: 1 straight ahead, side_dash_rate at ±90°, back_dash_rate at 180°,
// clipped to [0, 1].
double dash_direction_rate(const rcss::params::ServerParams& params, double direction_deg);

// A dash power clamped to [min_dash_power, max_dash_power].
double clamp_dash_power(const rcss::params::ServerParams& params, double power);

// A dash direction clamped to [min_dash_angle, max_dash_angle] degrees and
// rounded to a multiple of dash_angle_step.
double clamp_dash_direction(const rcss::params::ServerParams& params, double direction_deg);

// Body turn in radians for `(turn moment_deg)` at speed `speed` before noise:
// clamp(moment, minmoment, maxmoment)/(1 + inertia_moment·speed).
double turn_angle(const rcss::params::ServerParams& params,
                  const rcss::params::PlayerType& type, double moment_deg, double speed);

// Effective kick power (§5.5): power·kick_power_rate·(1 − 0.25·dir_diff/π −
// 0.25·dist_ball/kickable_margin); dir_diff in radians, dist_ball the gap
// between the player's and the ball's edges.
double kick_effective_power(const rcss::params::PlayerType& type, double power, double dir_diff,
                            double dist_ball);

// Radius of the kick noise (§5.5): kick_rand·(power/maxpower)·(pos_rate + speed_rate).
double kick_noise_radius(const rcss::params::ServerParams& params,
                         const rcss::params::PlayerType& type, double power, double dir_diff,
                         double dist_ball, double ball_speed);

// Tackle failure probability for the ball at `ball_rel` in body coordinates
// with exponent `exponent`; 1 or more means the tackle cannot succeed
// (including any ball behind the player while tackle_back_dist is 0).
double tackle_failure_probability(const rcss::params::ServerParams& params,
                                  const Eigen::Vector2d& ball_rel, double exponent);

// Effective tackle power (v12+) for direction `angle` (radians relative to the
// body, clamped to ±π) with the ball at body-relative angle `ball_angle`.
double tackle_effective_power(const rcss::params::ServerParams& params, double angle,
                              double ball_angle);

// Probability that a goalie catch succeeds with the ball at `ball_rel` in the
// catch frame (x along the catch direction); 0 outside the l_max rectangle.
double catch_probability(const rcss::params::ServerParams& params,
                         const rcss::params::PlayerType& type, const Eigen::Vector2d& ball_rel);

// True when `ball_rel` lies in the largest catch rectangle of `type`.
bool in_catchable_area(const rcss::params::ServerParams& params,
                       const rcss::params::PlayerType& type, const Eigen::Vector2d& ball_rel);

}  // namespace hamr::sim::physics::model
