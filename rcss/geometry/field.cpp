#include "rcss/geometry/field.hpp"

namespace hamr::rcss::geometry {
namespace {

// A rectangle with inclusive bounds, like rcssserver's RArea.
bool in_rect(const Eigen::Vector2d& p, double left, double right, double top, double bottom) {
  return p.x() >= left && p.x() <= right && p.y() >= top && p.y() <= bottom;
}

// `p` mirrored so that the goal of `side` lies at +x: then every
// side-dependent area is tested once, on the right.
Eigen::Vector2d towards_right(Side side, const Eigen::Vector2d& p) {
  return side == Side::Right ? p : Eigen::Vector2d(-p.x(), p.y());
}

}  // namespace

bool in_pitch(const Eigen::Vector2d& p, double margin) {
  return in_rect(p, -kPitchHalfLength - margin, kPitchHalfLength + margin,
                 -kPitchHalfWidth - margin, kPitchHalfWidth + margin);
}

bool in_penalty_area(Side side, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = towards_right(side, p);
  return in_rect(q, kPitchHalfLength - kPenaltyAreaLength, kPitchHalfLength,
                 -kPenaltyAreaWidth / 2.0, kPenaltyAreaWidth / 2.0);
}

bool in_goal_area(Side side, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = towards_right(side, p);
  return in_rect(q, kPitchHalfLength - kGoalAreaLength, kPitchHalfLength,
                 -kGoalAreaWidth / 2.0, kGoalAreaWidth / 2.0);
}

bool in_goal(Side side, const Eigen::Vector2d& p, double goal_width, double ball_size) {
  const Eigen::Vector2d q = towards_right(side, p);
  const double center_x = (kPitchLength + kGoalDepth) * 0.5 + ball_size;
  const double half_width = (goal_width + kGoalPostRadius) * 0.5;
  return in_rect(q, center_x - kGoalDepth * 0.5, center_x + kGoalDepth * 0.5, -half_width,
                 half_width);
}

Eigen::Vector2d goal_center(Side side) {
  return {side == Side::Left ? -kPitchHalfLength : kPitchHalfLength, 0.0};
}

Eigen::Vector2d side_frame(Side side, const Eigen::Vector2d& p) {
  return side == Side::Left ? p : Eigen::Vector2d(-p.x(), -p.y());
}

Eigen::Vector2d corner_kick_spot(const Eigen::Vector2d& p, double margin) {
  const double x = kPitchHalfLength - margin;
  const double y = kPitchHalfWidth - margin;
  return {p.x() > 0.0 ? x : -x, p.y() > 0.0 ? y : -y};
}

}  // namespace hamr::rcss::geometry
