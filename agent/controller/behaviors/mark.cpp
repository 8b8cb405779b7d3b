#include "agent/controller/behaviors/mark.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <utility>

namespace hamr::agent::controller::behaviors {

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
  const auto command =
      model().go_to(state, spot(target->position), 1.0, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  const bool threat =
      state.ball.known() && (state.ball.position - target->position).norm() < 20.0;
  return body_vote(*command, threat ? 0.7 : 0.6);
}

}  // namespace hamr::agent::controller::behaviors
