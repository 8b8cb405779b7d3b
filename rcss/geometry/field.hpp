#pragma once

#include <Eigen/Core>

#include "rcss/side.hpp"

namespace hamr::rcss::geometry {

// The hard-coded RCSS pitch (spec §6.1; rcssserver's ServerParam::PITCH_*
// and friends — they are not parameters). Global frame: origin at the centre
// spot, +x towards the right goal, +y towards the bottom touch line. Goal
// width is a server parameter (goal_width, default 14.02); kGoalWidth is the
// default, and the predicates below take it where it matters.

inline constexpr double kPitchLength = 105.0;
inline constexpr double kPitchWidth = 68.0;
inline constexpr double kPitchHalfLength = kPitchLength / 2.0;
inline constexpr double kPitchHalfWidth = kPitchWidth / 2.0;
// Players and the ball are kept within the pitch plus this margin.
inline constexpr double kPitchMargin = 5.0;
inline constexpr double kGoalWidth = 14.02;
inline constexpr double kGoalDepth = 2.44;
inline constexpr double kGoalPostRadius = 0.06;
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaWidth = 40.32;
inline constexpr double kGoalAreaLength = 5.5;
inline constexpr double kGoalAreaWidth = 18.32;
inline constexpr double kCenterCircleRadius = 9.15;
// Opponents must stay this far from the ball at kick-off.
inline constexpr double kKickOffClearDistance = kCenterCircleRadius;
inline constexpr double kPenaltySpotDistance = 11.0;
inline constexpr double kCornerArcRadius = 1.0;
// The corner kick spot is this far inside both the goal line and the touch
// line: (±51.5, ±33) for the default ckick_margin.
inline constexpr double kCornerKickMargin = 1.0;

// True when `p` lies on the pitch or within `margin` of it (boundary
// included): in_pitch(p, kPitchMargin) is the area players are kept in.
bool in_pitch(const Eigen::Vector2d& p, double margin = 0.0);

// True when `p` lies in the penalty area in front of the goal of `side`
// (the left goal is at x = −52.5), boundary included.
bool in_penalty_area(Side side, const Eigen::Vector2d& p);

// True when `p` lies in the goal area of `side`, boundary included.
bool in_goal_area(Side side, const Eigen::Vector2d& p);

// True when `p` lies inside the goal of `side`, as rcssserver's ball
// position check (Stadium::ballPosInfo) tests it: the goal-depth deep
// rectangle behind the line, shifted outwards by `ball_size`, spanning
// |y| ≤ (goal_width + kGoalPostRadius)/2, boundary included. Pass the
// ball_size and goal_width server parameters for the ball.
bool in_goal(Side side, const Eigen::Vector2d& p, double goal_width = kGoalWidth,
             double ball_size = 0.0);

// Centre of the goal of `side`: (−52.5, 0) for the left team.
Eigen::Vector2d goal_center(Side side);

// `p` seen from the team of `side`: unchanged for the left team, both
// coordinates negated for the right team (rcssserver mirrors absolute
// client inputs such as `(move X Y)` this way). Its own inverse.
Eigen::Vector2d side_frame(Side side, const Eigen::Vector2d& p);

// The corner kick spot nearest to `p`: the corner of the pitch moved
// `margin` (the ckick_margin parameter) inside both lines. As rcssserver's
// Referee::awardCornerKick, y = 0 counts as the top (y < 0) side.
Eigen::Vector2d corner_kick_spot(const Eigen::Vector2d& p, double margin = kCornerKickMargin);

}  // namespace hamr::rcss::geometry
