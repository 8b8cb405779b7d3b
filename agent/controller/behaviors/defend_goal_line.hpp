#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// DefendGoalLine (goalie): stands on the line from our goal centre to the
// ball, narrowing the shooter's angle: 25% of the ball's distance out from
// the goal centre, between 1 m and 6 m, at least 1 m in front of the goal
// line and within the goal mouth (|y| ≤ goal_width/2 − 0.5). There it turns
// side-on to the ball (within 20°, the square direction nearer its body),
// so a shot to either side needs no turn. Utility 0.45; declines for field
// players, without the ball, or at the spot in its stance.
class DefendGoalLine : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  [[nodiscard]] Eigen::Vector2d spot(const State& state) const;
  // The side-on body direction (degrees, team frame) for the ball now.
  [[nodiscard]] double stance_deg(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
