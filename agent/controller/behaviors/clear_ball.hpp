#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// ClearBall: kicks the ball as hard as the kick model allows away from our
// goal, 30 m upfield towards the touch line on the ball's side. Utility 0.8
// in our third (x < −17.5) under pressure (an opponent within 4 m), 0.6 in
// our third otherwise, elsewhere 0.15 + 0.4·ramp(4 m − nearest opponent, 0,
// 3 m) in our half and 0.1 beyond. Declines without the ball.
class ClearBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where a clearance from `from` aims.
  [[nodiscard]] static Eigen::Vector2d target(const Eigen::Vector2d& from);

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
