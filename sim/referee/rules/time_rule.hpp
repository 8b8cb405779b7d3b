#pragma once

#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// The game clock (rcssserver TimeRef): half_time at the end of each normal
// half, time_up / time_extended / time_up_without_a_team at the end of normal
// time, extra halves, golden goal, time_up at the end of the last half
// unless a tie goes to the penalty shoot-out (PenaltyRule). The half under
// way is World::half, which it advances. Inactive in before_kick_off,
// time_over and stoppages.
class TimeRule final : public Rule {
 public:
  void analyse(Referee& referee) override;
};

}  // namespace hamr::sim::referee::rules
