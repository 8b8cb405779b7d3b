#pragma once

#include "agent/controller/action.hpp"

namespace hamr::agent::controller {

// A behavior's answer for one cycle: the action it proposes and how useful
// it believes that action is (its utility, or "vote"; >= 0, 0 = abstain).
struct Vote {
  Action action;
  double utility = 0.0;

  bool operator==(const Vote&) const = default;
};

}  // namespace hamr::agent::controller
