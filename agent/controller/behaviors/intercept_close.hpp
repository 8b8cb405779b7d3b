#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// InterceptClose: the ball can be under control within two cycles: the
// first command of BodyModel::intercept's chase (a turn or a dash, or a
// turn to face a ball that comes to us), utility 0.95 (above the
// positional behaviors, below catching). Declines otherwise, and when the
// ball is already kickable.
class InterceptClose : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  static constexpr int kHorizon = 2;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
