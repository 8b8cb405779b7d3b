#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// CatchBall (goalie only): during play on, with the ball inside our penalty
// area and within the catchable length, catches towards it (direction
// limited to [min_catch_angle, max_catch_angle]). Utility 1.0, above every
// other behavior; declines otherwise.
class CatchBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
