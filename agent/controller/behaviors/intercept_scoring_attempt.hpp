#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// InterceptScoringAttempt: the ball is on its way into our goal (its decaying
// path crosses our goal line between the posts, plus 1 m): run to the point
// of that path nearest to us (a goalie whose point lies behind it, more than
// 150° off its body, dashes backwards instead of turning). Utility 0.92 for
// the goalie, 0.75 for a field player; declines when no shot is on.
class InterceptScoringAttempt : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where a shot now would cross our goal line, or nothing when the ball is
  // not heading into the goal or stops short of it.
  [[nodiscard]] std::optional<Eigen::Vector2d> goal_crossing(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
