#pragma once

#include <optional>
#include <string_view>

#include "rcss/side.hpp"

namespace hamr::rcss {

// The referee's play modes with the ids monitors and game logs use
// (rcssserver `PlayMode`). The suffix L/R is the side that takes a set play,
// the side that offended for an infringement, and the side that scored for
// GoalL/GoalR.
enum class PlayMode {
  Null = 0,
  BeforeKickOff = 1,
  TimeOver = 2,
  PlayOn = 3,
  KickOffL = 4,
  KickOffR = 5,
  KickInL = 6,
  KickInR = 7,
  FreeKickL = 8,
  FreeKickR = 9,
  CornerKickL = 10,
  CornerKickR = 11,
  GoalKickL = 12,
  GoalKickR = 13,
  GoalL = 14,
  GoalR = 15,
  DropBall = 16,
  OffsideL = 17,
  OffsideR = 18,
  PenaltyKickL = 19,
  PenaltyKickR = 20,
  FirstHalfOver = 21,
  Pause = 22,
  HumanJudge = 23,
  FoulChargeL = 24,
  FoulChargeR = 25,
  FoulPushL = 26,
  FoulPushR = 27,
  FoulMultipleAttackL = 28,
  FoulMultipleAttackR = 29,
  FoulBallOutL = 30,
  FoulBallOutR = 31,
  BackPassL = 32,
  BackPassR = 33,
  FreeKickFaultL = 34,
  FreeKickFaultR = 35,
  CatchFaultL = 36,
  CatchFaultR = 37,
  IndirectFreeKickL = 38,
  IndirectFreeKickR = 39,
  PenaltySetupL = 40,
  PenaltySetupR = 41,
  PenaltyReadyL = 42,
  PenaltyReadyR = 43,
  PenaltyTakenL = 44,
  PenaltyTakenR = 45,
  PenaltyMissL = 46,
  PenaltyMissR = 47,
  PenaltyScoreL = 48,
  PenaltyScoreR = 49,
  IllegalDefenseL = 50,
  IllegalDefenseR = 51,
};

inline constexpr int kPlayModeCount = 52;

// The wire name, e.g. "kick_off_l"; "" for Null.
std::string_view to_string(PlayMode mode);

// The mode named `name`, or nothing for an unknown name.
std::optional<PlayMode> play_mode_from_string(std::string_view name);

// Modes in which the game clock stands still while the world still moves
// (goal, offside, fouls, back pass, free-kick and catch faults, illegal
// defense).
bool is_stoppage(PlayMode mode);

// Modes in which kicks and tackles have no effect on the ball.
bool ignores_kicks(PlayMode mode);

// What the side named by a mode's _l/_r suffix did or is about to do.
enum class ModeRole {
  // Takes the set play: kick_off, kick_in, free_kick, indirect_free_kick,
  // corner_kick, goal_kick, penalty_kick, penalty_setup/ready/taken.
  Taker,
  // Committed the infringement; the other side takes the free kick:
  // offside, foul_*, back_pass, free_kick_fault, catch_fault, illegal_defense.
  Offender,
  // Scored (goal); the other side kicks off next.
  Scorer,
  // Took the penalty kick whose outcome is announced (penalty_miss,
  // penalty_score); neither side has a restart to take yet.
  Kicker,
};

// The side a mode's suffix names and that side's role.
struct ModeSide {
  Side side = Side::Left;
  ModeRole role = ModeRole::Taker;
};

// The side named by `mode`'s _l/_r suffix and its role; nothing for modes
// without a side (null, before_kick_off, time_over, play_on, drop_ball,
// first_half_over, pause, human_judge).
std::optional<ModeSide> mode_side(PlayMode mode);

}  // namespace hamr::rcss
