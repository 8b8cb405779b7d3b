#include "rcss/geometry/angles.hpp"

#include <cmath>

namespace hamr::rcss::geometry {

double normalize_rad(double radians) {
  if (std::fabs(radians) > kTwoPi) {
    radians = std::fmod(radians, kTwoPi);
  }
  if (radians < -kPi) {
    radians += kTwoPi;
  }
  if (radians > kPi) {
    radians -= kTwoPi;
  }
  return radians;
}

double normalize_deg(double degrees) {
  if (std::fabs(degrees) > 360.0) {
    degrees = std::fmod(degrees, 360.0);
  }
  if (degrees < -180.0) {
    degrees += 360.0;
  }
  if (degrees > 180.0) {
    degrees -= 360.0;
  }
  return degrees;
}

Eigen::Vector2d polar(double length, double radians) {
  return {length * std::cos(radians), length * std::sin(radians)};
}

double angle_of(const Eigen::Vector2d& v) {
  if (v.x() == 0.0 && v.y() == 0.0) {
    return 0.0;
  }
  return std::atan2(v.y(), v.x());
}

}  // namespace hamr::rcss::geometry
