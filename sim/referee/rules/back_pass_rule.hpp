#pragma once

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Back pass (rcssserver CatchRef, back_passes): a goalie catching (or
// punching) a ball last played deliberately by a teammate, with no opponent
// touch in between → back_pass_x, 30 cycles, indirect_free_kick for the
// opponents with the ball out of the goal area. Runs before CatchRule; leaves
// catches outside the penalty area to it.
class BackPassRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void on_catch(Referee& referee, const world::Player& goalie) override;
  void on_punch(Referee& referee, const world::Player& goalie) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  void note_kick(Referee& referee, const world::Player& kicker);
  void call_back_pass(Referee& referee, rcss::Side side);

  bool left_touched_ = false;   // this cycle
  bool right_touched_ = false;  // this cycle
  const world::Player* last_passer_ = nullptr;
  const world::Player* before_last_passer_ = nullptr;
  int last_pass_time_ = -1;
  int after_back_pass_ = 0;
};

}  // namespace hamr::sim::referee::rules
