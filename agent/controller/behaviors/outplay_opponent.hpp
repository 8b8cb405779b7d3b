#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// OutplayOpponent: with an opponent within 5 m ahead (within 60° of the
// line to the opponents' goal), kicks the ball past him — 4 m behind him
// and 3 m to the freer side — to run after it. Utility 0.55 when no other
// opponent is within 3 m of that spot, 0.3 when one is within 3 m but not
// 1.5 m; declines otherwise, with no opponent ahead, or without the ball.
class OutplayOpponent : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
