#pragma once

#include "agent/controller/state.hpp"

#include <Eigen/Core>

namespace hamr::agent::controller::behaviors {

// Who takes the current set play, seen from our team.
enum class ModeOwner { None, Us, Them };

// The owner of `state.play_mode`: the L/R suffix resolved with `state.side`
// (for fouls and other infringements the suffix names the offender, so the
// set play that follows belongs to the other team; rcss::PlayMode's comment).
// Goals count for the team that conceded, which kicks off next.
[[nodiscard]] ModeOwner mode_owner(const State& state);

// The opponents' goal centre (52.5, 0) and ours (−52.5, 0) in the team frame.
[[nodiscard]] Eigen::Vector2d their_goal();
[[nodiscard]] Eigen::Vector2d our_goal();

// The smallest distance from a known opponent to the segment `from`–`to`;
// `far` when no opponent is known.
[[nodiscard]] double lane_clearance(const State& state, const Eigen::Vector2d& from,
                                    const Eigen::Vector2d& to, double far = 100.0);

// Distance from `point` to the nearest known opponent (`far` when none), and
// that opponent's unum (0 when none) through `unum` if not null.
[[nodiscard]] double nearest_opponent(const State& state, const Eigen::Vector2d& point,
                                      int* unum = nullptr, double far = 100.0);

// Our attackers' offside line: the x of the second-deepest known opponent
// (the deepest is usually the goalie), at least the ball's x and 0 (no
// offside in our own half).
[[nodiscard]] double offside_line(const State& state);

// `value` mapped linearly from [lo, hi] onto [0, 1], clamped.
[[nodiscard]] double ramp(double value, double lo, double hi);

}  // namespace hamr::agent::controller::behaviors
