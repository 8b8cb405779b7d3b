#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"

#include "agent/controller/behaviors/goalie_reach.hpp"
#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kSaveTolerance = 0.3;
// The goalie plans to have the ball this far inside its catch reach.
constexpr double kSaveCatchMargin = 0.1;
// Cycles of a shot's path the goalie looks at (a 3.0 m/cycle shot from
// 30 m crosses the line in about 14).
constexpr int kSaveHorizon = 30;

}  // namespace

std::optional<Eigen::Vector2d> goal_crossing(const BodyModel& model, const State& state) {
  const Eigen::Vector2d velocity = state.ball.velocity;
  if (!state.ball.known() || velocity.x() >= 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d ball = state.ball.position;
  const double t = (our_goal().x() - ball.x()) / velocity.x();
  const Eigen::Vector2d crossing = ball + t * velocity;
  if (std::fabs(crossing.y()) > model.server().goal_width / 2.0 + 1.0) {
    return std::nullopt;
  }
  const double reach = velocity.norm() / (1.0 - model.server().ball_decay);
  if (reach < (crossing - ball).norm()) {
    return std::nullopt;
  }
  return crossing;
}

std::optional<SavePoint> InterceptScoringAttempt::save_point(const State& state) const {
  if (!goal_crossing(model(), state)) {
    return std::nullopt;
  }
  const GoalieReach reach(model());
  const double catch_reach = reach.catch_reach() - kSaveCatchMargin;
  std::optional<SavePoint> nearest;
  double smallest_gap = 0.0;
  for (int cycle = 1; cycle <= kSaveHorizon; ++cycle) {
    const Eigen::Vector2d ball = model().ball_after(state, cycle);
    if (ball.x() < our_goal().x()) {
      break;
    }
    if (reach.reaches(state, ball, cycle, catch_reach)) {
      return SavePoint{ball, cycle, true};
    }
    const double gap = (reach.after_dashes(state, ball, cycle) - ball).norm() - catch_reach;
    if (!nearest || gap < smallest_gap) {
      nearest = SavePoint{ball, cycle, false};
      smallest_gap = gap;
    }
  }
  return nearest;
}

Vote InterceptScoringAttempt::do_gen_action(const State& state) {
  if (state.self_goalie) {
    const auto save = save_point(state);
    if (!save) {
      return {};
    }
    // Straight at the point the ball will be when we can catch it, in any
    // direction off the body: a shot leaves no cycle to turn.
    return body_vote(GoalieReach(model()).dash_at(state, save->ball), 0.92);
  }
  const auto crossing = goal_crossing(model(), state);
  if (!crossing) {
    return {};
  }
  const Eigen::Vector2d ball = state.ball.position;
  const Eigen::Vector2d path = *crossing - ball;
  const double t = std::clamp((state.self().position - ball).dot(path) / path.squaredNorm(), 0.0, 1.0);
  const Eigen::Vector2d target = ball + t * path;
  const auto command = model().go_to(state, target, kSaveTolerance, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, 0.75);
}

}  // namespace hamr::agent::controller::behaviors
