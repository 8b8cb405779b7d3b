#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// DefendGoalLine (goalie): stands on the line from our goal centre to the
// ball, narrowing the shooter's angle: 15% of the ball's distance out from
// the goal centre, between 1 m and 5 m, at least 1 m in front of the goal
// line and within the goal mouth (|y| ≤ goal_width/2 − 0.5). Utility 0.45;
// declines for field players, without the ball, or within 0.5 m of the
// spot.
class DefendGoalLine : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  [[nodiscard]] Eigen::Vector2d spot(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
