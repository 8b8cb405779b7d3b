#pragma once

#include <optional>

#include <Eigen/Core>

#include "rcss/side.hpp"

// Areas of the pitch the referee tests and the ball placements it makes
// (rcssserver Referee::truncateToPitch, moveOutOfPenalty, …). `side` always
// names the team whose goal the area belongs to (Left: the area at x < 0).
namespace hamr::sim::referee::pitch_areas {

// Inside the pitch proper (|x| ≤ 52.5, |y| ≤ 34).
bool in_pitch(const Eigen::Vector2d& pos);
// Inside the penalty area of `side`'s goal (either, if empty), enlarged by
// `margin` on every edge (the referee uses the ball size).
bool in_penalty_area(std::optional<rcss::Side> side, const Eigen::Vector2d& pos,
                     double margin = 0.0);
// Inside the goal area of `side`'s goal.
bool in_goal_area(rcss::Side side, const Eigen::Vector2d& pos);
// The nearest point of the pitch.
Eigen::Vector2d truncate_to_pitch(const Eigen::Vector2d& pos);
// Out of `side`'s penalty area (either, if empty): a point inside is moved to
// the area's outer corner on its side of the pitch.
Eigen::Vector2d move_out_of_penalty(std::optional<rcss::Side> side, const Eigen::Vector2d& pos);
// Out of `side`'s goal area (either, if empty): x moved to the area's edge.
Eigen::Vector2d move_out_of_goal_area(std::optional<rcss::Side> side, const Eigen::Vector2d& pos);

// The ball went from `prev` to `ball` over the goal line of `goal`'s side
// between the posts (rcssserver Referee::crossGoalLine): it was on the pitch
// side of the line (+ ball size) before and is beyond it now, and the line
// through both points meets the goal line within goal_width/2 + post radius.
bool crossed_goal_line(rcss::Side goal, const Eigen::Vector2d& prev, const Eigen::Vector2d& ball,
                       double ball_size, double goal_width);

}  // namespace hamr::sim::referee::pitch_areas
