#include "agent/sequencer/replan_reason.hpp"

namespace hamr::agent::sequencer {

std::string_view to_string(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::NoPlay:
      return "no_play";
    case ReplanReason::PlayDone:
      return "play_done";
    case ReplanReason::PlayTypeChanged:
      return "play_type_changed";
    case ReplanReason::DeadlinePassed:
      return "deadline_passed";
    case ReplanReason::Stuck:
      return "stuck";
    case ReplanReason::Looping:
      return "looping";
    case ReplanReason::CoordinatorAlert:
      return "coordinator_alert";
  }
  return "";
}

}  // namespace hamr::agent::sequencer
