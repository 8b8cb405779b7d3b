#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// HoldBall (goalie only): after a catch, while our free kick lasts and the
// ball is at the goalie's feet, turns the body upfield (0°) to prepare the
// kick-out instead of kicking at once. Utility 0.5 while facing more than
// 10° off upfield; declines for field players, in other modes and once
// facing upfield (then the kick-out behaviors take over).
class HoldBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
