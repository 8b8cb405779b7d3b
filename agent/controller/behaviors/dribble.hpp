#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// Dribble: kicks the ball a few metres ahead (it travels `length` and
// still rolls at 0.5 there) in the most open of five directions around the
// line to the opponents' goal (0°, ±30°, ±60°), and lets Intercept run after
// it. Utility 0.35 + 0.35·ramp(lane, 1 m, 5 m) for that direction's 8 m
// lane, less 0.05 per 30° off the goal line. Declines when the ball is not
// kickable.
class Dribble : public SoccerBehavior {
 public:
  Dribble(std::string name, const BodyModel& model, double length = 5.0);

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double length_;
};

}  // namespace hamr::agent::controller::behaviors
