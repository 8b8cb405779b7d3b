#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// DefendGoalLine (goalie): keeps between the ball and the goal, 1 m in
// front of the goal line, at the ball's y scaled into the goal mouth
// (|y| ≤ goal_width/2 − 0.5). Utility 0.45; declines for field players,
// without the ball, or within 0.5 m of the spot.
class DefendGoalLine : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  [[nodiscard]] Eigen::Vector2d spot(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
