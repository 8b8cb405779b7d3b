#include "agent/controller/behaviors/accelerate_ball_to_velocity.hpp"

namespace hamr::agent::controller::behaviors {

Vote AccelerateBallToVelocity::do_gen_action(const State& state) {
  if (!velocity_ || (state.ball.velocity - *velocity_).norm() <= 0.05) {
    return {};
  }
  const auto plan = model().kick_for_velocity(state, *velocity_);
  if (!plan) {
    return {};
  }
  return body_vote(plan->kick, 0.2);
}

}  // namespace hamr::agent::controller::behaviors
