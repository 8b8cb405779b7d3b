#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

std::optional<Eigen::Vector2d> InterceptScoringAttempt::goal_crossing(const State& state) const {
  const Eigen::Vector2d velocity = state.ball.velocity;
  if (!state.ball.known() || velocity.x() >= 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d ball = state.ball.position;
  const double t = (our_goal().x() - ball.x()) / velocity.x();
  const Eigen::Vector2d crossing = ball + t * velocity;
  if (std::fabs(crossing.y()) > model().server().goal_width / 2.0 + 1.0) {
    return std::nullopt;
  }
  const double reach = velocity.norm() / (1.0 - model().server().ball_decay);
  if (reach < (crossing - ball).norm()) {
    return std::nullopt;
  }
  return crossing;
}

Vote InterceptScoringAttempt::do_gen_action(const State& state) {
  const auto crossing = goal_crossing(state);
  if (!crossing) {
    return {};
  }
  const Eigen::Vector2d ball = state.ball.position;
  const Eigen::Vector2d path = *crossing - ball;
  const double t = std::clamp((state.self().position - ball).dot(path) / path.squaredNorm(), 0.0, 1.0);
  const auto command =
      model().go_to(state, ball + t * path, 0.3, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, state.self_goalie ? 0.92 : 0.75);
}

}  // namespace hamr::agent::controller::behaviors
