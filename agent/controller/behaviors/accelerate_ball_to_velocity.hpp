#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// AccelerateBallToVelocity: kicks the ball towards a velocity the caller
// sets, over as many kicks as the kick model needs (each cycle the one kick
// that gets closest). Utility 0.2 while the ball's velocity is more than
// 0.05 from it; declines without a target or when the ball is not kickable.
class AccelerateBallToVelocity : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_velocity(const Eigen::Vector2d& velocity) { velocity_ = velocity; }

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::optional<Eigen::Vector2d> velocity_;
};

}  // namespace hamr::agent::controller::behaviors
