#pragma once

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Fouls from successful tackles (§4.5, rcssserver FoulRef/checkFoul):
// foul_charge_x with the ball at the tackler, yellow/red cards, 30 cycles,
// then free_kick (indirect_free_kick inside the offender's penalty area) for
// the other side. An intentional foul also freezes the fouled players.
class FoulRule final : public Rule {
 public:
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  int after_foul_ = 0;
};

}  // namespace hamr::sim::referee::rules
