#include "agent/controller/behaviors/intercept_close.hpp"

namespace hamr::agent::controller::behaviors {

Vote InterceptClose::do_gen_action(const State& state) {
  if (model().kickable(state)) {
    return {};
  }
  const auto plan = model().intercept(state, kHorizon);
  if (!plan) {
    return {};
  }
  return body_vote(plan->command, 0.95);
}

}  // namespace hamr::agent::controller::behaviors
