#pragma once

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// A set play not taken within drop_ball_time cycles becomes a drop ball
// (rcssserver FreeKickRef timer).
class SetPlayTimeoutRule final : public Rule {
 public:
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  int timer_ = -1;  // cycles left before the drop ball; −1 when not running
};

}  // namespace hamr::sim::referee::rules
