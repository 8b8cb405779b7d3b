#pragma once

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Keeps the opponents of the side taking a set play 9.15 m (+ size) from
// the ball every cycle and at every mode change, and during goal kicks out of
// the penalty area; an opponent touching the ball during a goal kick gives
// the goal kick again (rcssserver FreeKickRef). Players are kept within the
// pitch margin.
class SetPlayClearanceRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;
};

}  // namespace hamr::sim::referee::rules
