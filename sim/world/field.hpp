#pragma once

#include <Eigen/Core>

#include "rcss/geometry/field.hpp"

namespace hamr::sim::world {

// The pitch geometry (rcss::geometry, §6.1) under the names the simulator
// uses. Global frame: origin at the centre spot, +x towards the right goal.
using rcss::geometry::kCornerKickMargin;
using rcss::geometry::kGoalAreaLength;
using rcss::geometry::kGoalDepth;
using rcss::geometry::kGoalPostRadius;
using rcss::geometry::kKickOffClearDistance;
using rcss::geometry::kPenaltyAreaLength;
using rcss::geometry::kPitchHalfLength;
using rcss::geometry::kPitchHalfWidth;
using rcss::geometry::kPitchLength;
using rcss::geometry::kPitchMargin;
using rcss::geometry::kPitchWidth;
inline constexpr double kPenaltyAreaHalfWidth = rcss::geometry::kPenaltyAreaWidth / 2.0;
inline constexpr double kGoalAreaHalfWidth = rcss::geometry::kGoalAreaWidth / 2.0;
inline constexpr double kCentreCircleRadius = rcss::geometry::kCenterCircleRadius;

// Cycles the referee waits after a goal before the next kick-off.
inline constexpr int kAfterGoalWait = 50;
// Cycles of every other stoppage (offside, fouls, faults).
inline constexpr int kStoppageWait = 30;
// Cycles at the end of a stoppage during which the offenders are cleared.
inline constexpr int kClearTime = 5;

// Where an unconnected or disconnected player waits: (−3·unum·s, −37).
inline Eigen::Vector2d off_pitch_position(double side_sign, int unum) {
  return {-3.0 * unum * side_sign, -37.0};
}

}  // namespace hamr::sim::world
