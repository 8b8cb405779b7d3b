#pragma once

#include "agent/controller/state.hpp"

#include <optional>
#include <string_view>

namespace hamr::agent::sequencer {

// The thesis' play types (§4.2.2): what the team is trying to do now. Open
// play has four (two without the ball, two with it); every set play has an
// "us" and a "them" type.
enum class PlayType {
  ReclaimBall,  // they have the ball: win it back
  Trap,         // they have the ball: step up and leave their forwards offside
  Drive,        // we have the ball: carry it up the pitch
  Scoring,      // we have the ball near their goal: shoot
  KickoffUs,
  KickoffThem,
  CornerKickUs,
  CornerKickThem,
  PenaltyUs,
  PenaltyThem,
  GoalKickUs,
  GoalKickThem,
  FreekickUs,
  FreekickThem,
};

// "RECLAIM_BALL", "TRAP", "DRIVE", "SCORING", "KICKOFF_US", … (the thesis'
// spelling, used by telemetry and the injected `play` goal).
std::string_view to_string(PlayType type);
std::optional<PlayType> play_type_from_string(std::string_view text);

// True for the set-play types (everything but ReclaimBall, Trap, Drive and
// Scoring).
bool is_set_play(PlayType type);

// The set-play type the play mode in `state` calls for (kick-ins and goalie
// catches count as free kicks; before kick-off and after goals as
// kick-offs), or nothing in open play. From state.high_level.situation.
std::optional<PlayType> set_play_for(const controller::State& state);

// True when `type` fits the situation in `state`: a set play only during
// that set play; ReclaimBall and Trap only in open play without the ball,
// Drive and Scoring only in open play with it (possession Us). Possession
// Nobody fits every open-play type.
bool fits(PlayType type, const controller::State& state);

}  // namespace hamr::agent::sequencer
