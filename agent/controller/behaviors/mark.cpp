#include "agent/controller/behaviors/mark.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kCalmPower = 60.0;

}  // namespace

Mark::Mark(std::string name, const BodyModel& model, double distance)
    : SoccerBehavior(std::move(name), model), distance_(distance) {}

Eigen::Vector2d Mark::spot(const Eigen::Vector2d& opponent) const {
  const Eigen::Vector2d to_goal = our_goal() - opponent;
  const double length = to_goal.norm();
  return length <= distance_ ? our_goal() : Eigen::Vector2d(opponent + to_goal / length * distance_);
}

Vote Mark::do_gen_action(const State& state) {
  const auto target = state.opponent(opponent_);
  if (!target || !target->known()) {
    return {};
  }
  const bool threat =
      state.ball.known() && (state.ball.position - target->position).norm() < 20.0;
  // Marking a man far from the ball is no sprint: dash as MoveToPos does.
  const double power =
      threat ? model().server().max_dash_power
             : std::min(kCalmPower, model().sustainable_power(state));
  const auto command = model().go_to(state, spot(target->position), 1.0, power);
  if (!command) {
    return {};
  }
  return body_vote(*command, threat ? 0.7 : 0.6);
}

}  // namespace hamr::agent::controller::behaviors
