#pragma once

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Ball out of the pitch (rcssserver TouchRef): over a goal line → corner
// kick or goal kick depending on the last toucher; over a touch line →
// kick_in for the side that did not touch it last, drop ball if nobody did.
class OutOfBoundsRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  void note(Referee& referee, const world::Player& player, double accel);

  const world::Player* last_touched_ = nullptr;
  int last_touched_time_ = -1;
  double last_touched_accel_ = 0.0;
};

}  // namespace hamr::sim::referee::rules
