#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// Intercept: runs to where the decaying ball can first be reached
// (BodyModel::intercept over `horizon` cycles). Utility 0.9 − 0.5·ramp(n, 0,
// 30) for an intercept in n cycles; declines when the ball is already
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
