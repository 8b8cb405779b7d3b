#include "agent/controller/behaviors/go_to.hpp"

#include <utility>

namespace hamr::agent::controller::behaviors {

GoTo::GoTo(std::string name, const BodyModel& model, double utility, double tolerance)
    : SoccerBehavior(std::move(name), model), utility_(utility), tolerance_(tolerance) {}

Vote GoTo::do_gen_action(const State& state) {
  if (!target_) {
    return {};
  }
  const auto command = model().go_to(state, *target_, tolerance_, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, utility_);
}

}  // namespace hamr::agent::controller::behaviors
