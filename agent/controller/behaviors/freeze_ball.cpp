#include "agent/controller/behaviors/freeze_ball.hpp"

namespace hamr::agent::controller::behaviors {

Vote FreezeBall::do_gen_action(const State& state) {
  if (state.ball.velocity.norm() <= 0.1) {
    return {};
  }
  const auto plan = model().kick_for_velocity(state, Eigen::Vector2d::Zero());
  if (!plan) {
    return {};
  }
  return body_vote(plan->kick, 0.25);
}

}  // namespace hamr::agent::controller::behaviors
