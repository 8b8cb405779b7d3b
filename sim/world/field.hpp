#pragma once

#include <Eigen/Core>

namespace hamr::sim::world {

// Hard-coded pitch geometry of rcssserver (not server parameters, §6.1).
// Global frame: origin at the centre spot, +x towards the right goal.
inline constexpr double kPitchLength = 105.0;
inline constexpr double kPitchWidth = 68.0;
inline constexpr double kPitchHalfLength = kPitchLength / 2.0;
inline constexpr double kPitchHalfWidth = kPitchWidth / 2.0;
inline constexpr double kPitchMargin = 5.0;
inline constexpr double kGoalDepth = 2.44;
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaHalfWidth = 40.32 / 2.0;
inline constexpr double kGoalAreaLength = 5.5;
inline constexpr double kGoalAreaHalfWidth = 18.32 / 2.0;
inline constexpr double kCentreCircleRadius = 9.15;
inline constexpr double kKickOffClearDistance = 9.15;
inline constexpr double kCornerKickMargin = 1.0;
inline constexpr double kGoalPostRadius = 0.06;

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
