#include "rcss/play_mode.hpp"

#include <array>

namespace hamr::rcss {
namespace {

constexpr std::array<std::string_view, kPlayModeCount> kNames = {
    "",
    "before_kick_off",
    "time_over",
    "play_on",
    "kick_off_l",
    "kick_off_r",
    "kick_in_l",
    "kick_in_r",
    "free_kick_l",
    "free_kick_r",
    "corner_kick_l",
    "corner_kick_r",
    "goal_kick_l",
    "goal_kick_r",
    "goal_l",
    "goal_r",
    "drop_ball",
    "offside_l",
    "offside_r",
    "penalty_kick_l",
    "penalty_kick_r",
    "first_half_over",
    "pause",
    "human_judge",
    "foul_charge_l",
    "foul_charge_r",
    "foul_push_l",
    "foul_push_r",
    "foul_multiple_attack_l",
    "foul_multiple_attack_r",
    "foul_ballout_l",
    "foul_ballout_r",
    "back_pass_l",
    "back_pass_r",
    "free_kick_fault_l",
    "free_kick_fault_r",
    "catch_fault_l",
    "catch_fault_r",
    "indirect_free_kick_l",
    "indirect_free_kick_r",
    "penalty_setup_l",
    "penalty_setup_r",
    "penalty_ready_l",
    "penalty_ready_r",
    "penalty_taken_l",
    "penalty_taken_r",
    "penalty_miss_l",
    "penalty_miss_r",
    "penalty_score_l",
    "penalty_score_r",
    "illegal_defense_l",
    "illegal_defense_r",
};

}  // namespace

std::string_view to_string(PlayMode mode) { return kNames[static_cast<std::size_t>(mode)]; }

std::optional<PlayMode> play_mode_from_string(std::string_view name) {
  if (name.empty()) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) {
      return static_cast<PlayMode>(i);
    }
  }
  return std::nullopt;
}

bool is_stoppage(PlayMode mode) {
  switch (mode) {
    case PlayMode::GoalL:
    case PlayMode::GoalR:
    case PlayMode::OffsideL:
    case PlayMode::OffsideR:
    case PlayMode::IllegalDefenseL:
    case PlayMode::IllegalDefenseR:
    case PlayMode::FoulChargeL:
    case PlayMode::FoulChargeR:
    case PlayMode::FoulPushL:
    case PlayMode::FoulPushR:
    case PlayMode::BackPassL:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultL:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultL:
    case PlayMode::CatchFaultR:
      return true;
    default:
      return false;
  }
}

bool ignores_kicks(PlayMode mode) {
  return mode == PlayMode::BeforeKickOff || mode == PlayMode::TimeOver || is_stoppage(mode);
}

std::optional<ModeSide> mode_side(PlayMode mode) {
  // No default: a new mode must be classified here (-Wswitch).
  switch (mode) {
    case PlayMode::Null:
    case PlayMode::BeforeKickOff:
    case PlayMode::TimeOver:
    case PlayMode::PlayOn:
    case PlayMode::DropBall:
    case PlayMode::FirstHalfOver:
    case PlayMode::Pause:
    case PlayMode::HumanJudge:
      return std::nullopt;
    case PlayMode::KickOffL:
    case PlayMode::KickInL:
    case PlayMode::FreeKickL:
    case PlayMode::CornerKickL:
    case PlayMode::GoalKickL:
    case PlayMode::PenaltyKickL:
    case PlayMode::IndirectFreeKickL:
    case PlayMode::PenaltySetupL:
    case PlayMode::PenaltyReadyL:
    case PlayMode::PenaltyTakenL:
      return ModeSide{Side::Left, ModeRole::Taker};
    case PlayMode::KickOffR:
    case PlayMode::KickInR:
    case PlayMode::FreeKickR:
    case PlayMode::CornerKickR:
    case PlayMode::GoalKickR:
    case PlayMode::PenaltyKickR:
    case PlayMode::IndirectFreeKickR:
    case PlayMode::PenaltySetupR:
    case PlayMode::PenaltyReadyR:
    case PlayMode::PenaltyTakenR:
      return ModeSide{Side::Right, ModeRole::Taker};
    case PlayMode::OffsideL:
    case PlayMode::FoulChargeL:
    case PlayMode::FoulPushL:
    case PlayMode::FoulMultipleAttackL:
    case PlayMode::FoulBallOutL:
    case PlayMode::BackPassL:
    case PlayMode::FreeKickFaultL:
    case PlayMode::CatchFaultL:
    case PlayMode::IllegalDefenseL:
      return ModeSide{Side::Left, ModeRole::Offender};
    case PlayMode::OffsideR:
    case PlayMode::FoulChargeR:
    case PlayMode::FoulPushR:
    case PlayMode::FoulMultipleAttackR:
    case PlayMode::FoulBallOutR:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultR:
    case PlayMode::IllegalDefenseR:
      return ModeSide{Side::Right, ModeRole::Offender};
    case PlayMode::GoalL:
      return ModeSide{Side::Left, ModeRole::Scorer};
    case PlayMode::GoalR:
      return ModeSide{Side::Right, ModeRole::Scorer};
    case PlayMode::PenaltyMissL:
    case PlayMode::PenaltyScoreL:
      return ModeSide{Side::Left, ModeRole::Kicker};
    case PlayMode::PenaltyMissR:
    case PlayMode::PenaltyScoreR:
      return ModeSide{Side::Right, ModeRole::Kicker};
  }
  return std::nullopt;
}

}  // namespace hamr::rcss
