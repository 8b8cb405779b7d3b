#include "server/match/match_state.hpp"

namespace hamr::server::match {

const char* to_string(MatchStatus status) {
  switch (status) {
    case MatchStatus::Starting:
      return "starting";
    case MatchStatus::Running:
      return "running";
    case MatchStatus::Finished:
      return "finished";
    case MatchStatus::Failed:
      return "failed";
    case MatchStatus::Aborted:
      return "aborted";
    case MatchStatus::Stopped:
      return "stopped";
  }
  return "failed";
}

const char* to_string(RobotState state) {
  switch (state) {
    case RobotState::Starting:
      return "starting";
    case RobotState::Running:
      return "running";
    case RobotState::Exited:
      return "exited";
    case RobotState::Killed:
      return "killed";
  }
  return "exited";
}

const char* side_name(rcss::Side side) { return side == rcss::Side::Left ? "left" : "right"; }

}  // namespace hamr::server::match
