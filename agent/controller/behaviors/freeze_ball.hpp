#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// FreezeBall: stops a kickable ball dead (the kick whose acceleration
// cancels the ball's velocity). Utility 0.25 while the ball moves faster
// than 0.1 per cycle; declines otherwise and when the ball is not kickable.
class FreezeBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
