#include "agent/controller/behaviors/move_to_pos.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kTolerance = 1.0;
constexpr double kFarOut = 10.0;

}  // namespace

MoveToPos::MoveToPos(std::string name, const BodyModel& model, double max_power)
    : SoccerBehavior(std::move(name), model), max_power_(max_power) {}

Vote MoveToPos::do_gen_action(const State& state) {
  if (!home_) {
    return {};
  }
  const double distance = (*home_ - state.self().position).norm();
  const double power =
      std::min(distance > kFarOut ? model().server().max_dash_power : max_power_,
               model().sustainable_power(state));
  const auto command = model().go_to(state, *home_, kTolerance, power);
  if (!command) {
    return {};
  }
  return body_vote(*command, 0.2 + 0.3 * ramp(distance, 1.0, 20.0));
}

}  // namespace hamr::agent::controller::behaviors
