#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// Intercept: chases the ball the way BodyModel::intercept plans it over
// `horizon` cycles (the first cycle it can be reached, by a dash along the
// body, an omni-dash or turns then dashes) and sends the plan's command:
// towards where the ball will be, never at where it is; when the ball comes
// within reach without a dash, a turn to face it. Utility 0.9 − 0.5·ramp(n,
// 0, 30) for an intercept in n cycles; declines when the ball is already
// kickable, unknown or out of reach within the horizon.
class Intercept : public SoccerBehavior {
 public:
  Intercept(std::string name, const BodyModel& model, int horizon = 50);

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  int horizon_;
};

}  // namespace hamr::agent::controller::behaviors
