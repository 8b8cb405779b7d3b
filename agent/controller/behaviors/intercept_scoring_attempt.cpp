#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kTolerance = 0.3;
// A point further off the body than this is behind the goalie: back dash.
constexpr double kBackDashOff = 150.0;

}  // namespace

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
  const Eigen::Vector2d target = ball + t * path;
  const double off = model().relative_angle(state, target);
  if (state.self_goalie && std::fabs(off) > kBackDashOff &&
      (target - state.self().position).norm() > kTolerance) {
    // Side-on in its stance, the goalie runs backwards rather than turn.
    return body_vote(rcss::commands::Dash{model().server().max_dash_power, 180.0}, 0.92);
  }
  const auto command = model().go_to(state, target, kTolerance, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, state.self_goalie ? 0.92 : 0.75);
}

}  // namespace hamr::agent::controller::behaviors
