#pragma once

#include <optional>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Illegal defense (rcssserver IllegalDefenseRef, only when
// illegal_defense_number > 0): after an opponent's kick with the ball in a
// team's half, illegal_defense_number or more of its players inside the box
// illegal_defense_dist_x deep and illegal_defense_width wide in front of
// their goal for illegal_defense_duration consecutive cycles →
// illegal_defense_x, 30 cycles, free_kick for the other side at (∓41.5, 0).
class IllegalDefenseRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  std::optional<rcss::Side> last_kicker_side_;
  int last_kick_time_ = -1;
  int left_counter_ = 0;
  int right_counter_ = 0;
  int after_call_ = 0;
};

}  // namespace hamr::sim::referee::rules
