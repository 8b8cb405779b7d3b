#include "agent/controller/behaviors/intercept.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <utility>

namespace hamr::agent::controller::behaviors {

Intercept::Intercept(std::string name, const BodyModel& model, int horizon)
    : SoccerBehavior(std::move(name), model), horizon_(horizon) {}

Vote Intercept::do_gen_action(const State& state) {
  if (model().kickable(state)) {
    return {};
  }
  const auto plan = model().intercept(state, horizon_);
  if (!plan) {
    return {};
  }
  return body_vote(plan->command, 0.9 - 0.5 * ramp(plan->cycles, 0.0, 30.0));
}

}  // namespace hamr::agent::controller::behaviors
