#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// AlignNeckWithBody: turns the head back square with the body (turn_neck by
// minus the neck angle) on the neck channel. Utility 0.1, the fallback when
// nothing better uses the neck; declines when already within 1°.
class AlignNeckWithBody : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
