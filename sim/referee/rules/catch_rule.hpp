#pragma once

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Goalie catches (rcssserver CatchRef): a catch inside the own penalty area
// gives the goalie a free kick; outside it (or when the held ball is carried
// out) → catch_fault_x, 30 cycles, free_kick for the opponents with the ball
// out of the penalty area.
class CatchRule final : public Rule {
 public:
  void on_catch(Referee& referee, const world::Player& goalie) override;
  void on_punch(Referee& referee, const world::Player& goalie) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  int after_fault_ = 0;
};

}  // namespace hamr::sim::referee::rules
