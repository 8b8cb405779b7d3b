#pragma once

#include <Eigen/Core>

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Free-kick fault (rcssserver FreeKickRef, free_kick_faults): the taker of a
// set play who dashed and then plays the ball again before anyone else
// touched it → free_kick_fault_x, 30 cycles, free_kick for the other side.
// Runs before PlayOnRule so it sees the set-play mode of the first kick.
class FreeKickFaultRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  void check_taker(Referee& referee, const world::Player& player);
  void call_fault(Referee& referee, rcss::Side side);

  const world::Player* taker_ = nullptr;  // the set-play taker while nobody else touched
  int taker_dashes_ = 0;
  int after_fault_ = 0;
};

}  // namespace hamr::sim::referee::rules
