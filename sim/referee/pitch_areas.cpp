#include "sim/referee/pitch_areas.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/field.hpp"

namespace hamr::sim::referee::pitch_areas {

namespace {

using world::kGoalAreaHalfWidth;
using world::kGoalAreaLength;
using world::kPenaltyAreaHalfWidth;
using world::kPenaltyAreaLength;
using world::kPitchHalfLength;
using world::kPitchHalfWidth;

constexpr double kEpsilon = 1.0e-10;

bool covers(std::optional<rcss::Side> side, rcss::Side which) { return !side || *side == which; }

}  // namespace

bool in_pitch(const Eigen::Vector2d& pos) {
  return std::fabs(pos.x()) <= kPitchHalfLength && std::fabs(pos.y()) <= kPitchHalfWidth;
}

bool in_penalty_area(std::optional<rcss::Side> side, const Eigen::Vector2d& pos, double margin) {
  const bool in_y = std::fabs(pos.y()) <= kPenaltyAreaHalfWidth + margin;
  const double inner = kPitchHalfLength - kPenaltyAreaLength - margin;
  const double outer = kPitchHalfLength + margin;
  if (covers(side, rcss::Side::Left) && in_y && pos.x() <= -inner && pos.x() >= -outer) {
    return true;
  }
  return covers(side, rcss::Side::Right) && in_y && pos.x() >= inner && pos.x() <= outer;
}

bool in_goal_area(rcss::Side side, const Eigen::Vector2d& pos) {
  const double x = pos.x() * rcss::sign(side);
  return x <= -(kPitchHalfLength - kGoalAreaLength) && x >= -kPitchHalfLength &&
         std::fabs(pos.y()) <= kGoalAreaHalfWidth;
}

Eigen::Vector2d truncate_to_pitch(const Eigen::Vector2d& pos) {
  return {std::clamp(pos.x(), -kPitchHalfLength, kPitchHalfLength),
          std::clamp(pos.y(), -kPitchHalfWidth, kPitchHalfWidth)};
}

Eigen::Vector2d move_out_of_penalty(std::optional<rcss::Side> side, const Eigen::Vector2d& pos) {
  Eigen::Vector2d out = pos;
  const double edge = kPitchHalfLength - kPenaltyAreaLength;
  const auto to_corner = [&](double x) {
    out.x() = x;
    out.y() = out.y() > 0.0 ? kPenaltyAreaHalfWidth + kEpsilon : -kPenaltyAreaHalfWidth - kEpsilon;
  };
  if (covers(side, rcss::Side::Left) && out.x() <= -edge &&
      std::fabs(out.y()) <= kPenaltyAreaHalfWidth) {
    to_corner(-edge + kEpsilon);
  }
  if (covers(side, rcss::Side::Right) && out.x() >= edge &&
      std::fabs(out.y()) <= kPenaltyAreaHalfWidth) {
    to_corner(edge - kEpsilon);
  }
  return out;
}

Eigen::Vector2d move_out_of_goal_area(std::optional<rcss::Side> side, const Eigen::Vector2d& pos) {
  Eigen::Vector2d out = pos;
  const double edge = kPitchHalfLength - kGoalAreaLength;
  if (covers(side, rcss::Side::Left) && out.x() <= -edge &&
      std::fabs(out.y()) <= kGoalAreaHalfWidth) {
    out.x() = -edge + kEpsilon;
  }
  if (covers(side, rcss::Side::Right) && out.x() >= edge &&
      std::fabs(out.y()) <= kGoalAreaHalfWidth) {
    out.x() = edge - kEpsilon;
  }
  return out;
}

bool crossed_goal_line(rcss::Side goal, const Eigen::Vector2d& prev, const Eigen::Vector2d& ball,
                       double ball_size, double goal_width) {
  const double line = kPitchHalfLength + ball_size;
  const double half_mouth = goal_width * 0.5 + world::kGoalPostRadius;
  const double s = rcss::sign(goal);
  if (prev.x() == ball.x() || std::fabs(ball.x()) <= line || std::fabs(prev.x()) > line ||
      s * ball.x() >= 0.0) {
    return false;
  }
  if (std::fabs(prev.y()) > half_mouth && std::fabs(prev.x()) > kPitchHalfLength) {
    return false;
  }
  const double gradient = (ball.y() - prev.y()) / (ball.x() - prev.x());
  const double offset = prev.y() - gradient * prev.x();
  const double y = gradient * (line * -s) + offset;
  return std::fabs(y) <= half_mouth;
}

}  // namespace hamr::sim::referee::pitch_areas
