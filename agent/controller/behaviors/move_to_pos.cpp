#include "agent/controller/behaviors/move_to_pos.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kTolerance = 1.0;
constexpr double kFarOut = 10.0;
// Far from the ball a home need not be held exactly: the tolerance grows by
// this share of the distance to the ball, up to kMostTolerance.
constexpr double kToleranceShare = 0.1;
constexpr double kMostTolerance = 4.0;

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
  const double to_ball =
      state.ball.known() ? (state.ball.position - state.self().position).norm() : 0.0;
  const double tolerance = std::min(kTolerance + kToleranceShare * to_ball, kMostTolerance);
  const auto command = model().go_to(state, *home_, tolerance, power);
  if (!command) {
    return {};
  }
  return body_vote(*command, 0.2 + 0.3 * ramp(distance, 1.0, 20.0));
}

}  // namespace hamr::agent::controller::behaviors
