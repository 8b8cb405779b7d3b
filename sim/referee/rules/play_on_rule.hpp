#pragma once

#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// The switch from a set play to play_on (rcssserver FreeKickRef): when the
// ball is kicked or moves during kick_off, kick_in, free_kick, corner_kick,
// indirect_free_kick; when the ball leaves the penalty area during a goal
// kick.
class PlayOnRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void analyse(Referee& referee) override;
};

}  // namespace hamr::sim::referee::rules
