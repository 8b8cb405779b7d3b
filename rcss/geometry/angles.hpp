#pragma once

#include <numbers>

#include <Eigen/Core>

namespace hamr::rcss::geometry {

// Angle helpers in rcssserver's conventions: radians internally, degrees on
// the wire, angles measured from +x towards +y. The conversions multiply by
// the same precomputed factors rcssserver uses, so truncated and rounded
// degree output (head_angle, see directions) matches it bit for bit.

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

inline constexpr double deg_to_rad(double degrees) { return degrees * kDegToRad; }
inline constexpr double rad_to_deg(double radians) { return radians * kRadToDeg; }

// `radians` normalised to [−π, π] (both ends can occur), as rcssserver's
// normalize_angle: fmod only beyond ±2π, then one wrap.
double normalize_rad(double radians);
// `degrees` normalised to [−180, 180] the same way.
double normalize_deg(double degrees);

// The vector of `length` pointing at `radians`.
Eigen::Vector2d polar(double length, double radians);
// Direction of `v` in radians, atan2(y, x) ∈ [−π, π]; 0 for the zero vector.
double angle_of(const Eigen::Vector2d& v);

}  // namespace hamr::rcss::geometry
