#include "agent/world/high_level_state.hpp"

namespace hamr::agent::world {

std::string_view to_string(PlaySituation situation) {
  switch (situation) {
    case PlaySituation::BeforeKickOff:
      return "before_kick_off";
    case PlaySituation::PlayOn:
      return "play_on";
    case PlaySituation::KickOffUs:
      return "kick_off_us";
    case PlaySituation::KickOffThem:
      return "kick_off_them";
    case PlaySituation::KickInUs:
      return "kick_in_us";
    case PlaySituation::KickInThem:
      return "kick_in_them";
    case PlaySituation::CornerKickUs:
      return "corner_kick_us";
    case PlaySituation::CornerKickThem:
      return "corner_kick_them";
    case PlaySituation::GoalKickUs:
      return "goal_kick_us";
    case PlaySituation::GoalKickThem:
      return "goal_kick_them";
    case PlaySituation::FreeKickUs:
      return "free_kick_us";
    case PlaySituation::FreeKickThem:
      return "free_kick_them";
    case PlaySituation::PenaltyUs:
      return "penalty_us";
    case PlaySituation::PenaltyThem:
      return "penalty_them";
    case PlaySituation::GoalUs:
      return "goal_us";
    case PlaySituation::GoalThem:
      return "goal_them";
    case PlaySituation::TimeOver:
      return "time_over";
  }
  return "play_on";
}

}  // namespace hamr::agent::world
