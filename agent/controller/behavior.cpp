#include "agent/controller/behavior.hpp"

#include <cmath>
#include <utility>

namespace hamr::agent::controller {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::Idle:
      return "idle";
    case Status::Proposed:
      return "proposed";
    case Status::Declined:
      return "declined";
  }
  return "idle";
}

Behavior::Behavior(std::string name) : name_(std::move(name)) {}

Vote Behavior::gen_action(const State& state) {
  Vote vote = do_gen_action(state);
  last_cycle_ = state.cycle;
  // `!(u > 0)` also catches NaN.
  if (vote.action.empty() || !(vote.utility > 0.0)) {
    vote = Vote{};
    last_status_ = Status::Declined;
  } else {
    last_status_ = Status::Proposed;
  }
  last_utility_ = vote.utility;
  return vote;
}

}  // namespace hamr::agent::controller
