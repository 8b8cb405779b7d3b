#pragma once

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"

// Play-mode classifications the rules share.
namespace hamr::sim::referee::modes {

// `left` for Side::Left, `right` for Side::Right.
inline rcss::PlayMode for_side(rcss::Side side, rcss::PlayMode left, rcss::PlayMode right) {
  return side == rcss::Side::Left ? left : right;
}

// kick_off, kick_in, free_kick, corner_kick, indirect_free_kick of either side.
inline bool is_free_kick(rcss::PlayMode mode) {
  using rcss::PlayMode;
  switch (mode) {
    case PlayMode::KickOffL:
    case PlayMode::KickOffR:
    case PlayMode::KickInL:
    case PlayMode::KickInR:
    case PlayMode::FreeKickL:
    case PlayMode::FreeKickR:
    case PlayMode::CornerKickL:
    case PlayMode::CornerKickR:
    case PlayMode::IndirectFreeKickL:
    case PlayMode::IndirectFreeKickR:
      return true;
    default:
      return false;
  }
}

inline bool is_goal_kick(rcss::PlayMode mode) {
  return mode == rcss::PlayMode::GoalKickL || mode == rcss::PlayMode::GoalKickR;
}

// A goal was just scored or the match is over: nothing on the pitch counts.
inline bool is_goal_or_over(rcss::PlayMode mode) {
  return mode == rcss::PlayMode::GoalL || mode == rcss::PlayMode::GoalR ||
         mode == rcss::PlayMode::TimeOver;
}

inline bool is_penalty_shoot_out(rcss::PlayMode mode) {
  return mode >= rcss::PlayMode::PenaltySetupL && mode <= rcss::PlayMode::PenaltyScoreR;
}

}  // namespace hamr::sim::referee::modes
