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
  const auto command = model().go_to(state, plan->point, 0.5 * model().kickable_area(),
                                     model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, 0.95);
}

}  // namespace hamr::agent::controller::behaviors
