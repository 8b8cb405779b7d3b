#include "agent/controller/behaviors/catch_ball.hpp"

#include "agent/controller/behaviors/goalie_reach.hpp"
#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

namespace hamr::agent::controller::behaviors {

namespace {

// Kept inside the catch reach against the noise of the ball's estimate.
constexpr double kCatchReachMargin = 0.05;
// ... and kept this far inside the catchable rectangle's sides.
constexpr double kCatchInsideMargin = 0.01;

}  // namespace

Vote CatchBall::do_gen_action(const State& state) {
  if (state.play_mode != rcss::PlayMode::PlayOn || !state.self_goalie || !state.ball.known() ||
      !rcss::geometry::in_penalty_area(rcss::Side::Left, state.ball.position)) {
    return {};
  }
  // A team-mate's ball is not for the hands (a back pass gives them an
  // indirect free kick in our box), unless it would go in and cannot be
  // kicked away.
  if (state.catch_is_back_pass && (!goal_crossing(model(), state) || model().kickable(state))) {
    return {};
  }
  const GoalieReach reach(model());
  const Eigen::Vector2d to_ball = state.ball.position - state.self().position;
  if (to_ball.norm() > reach.catch_reach() - kCatchReachMargin ||
      state.cycle - last_catch_cycle_ < model().server().catch_ban_cycle) {
    return {};
  }
  // The ball in the body's frame; behind the catch's reach of directions
  // a catch would only fail and ban the next ones.
  const Eigen::Vector2d relative = rcss::geometry::polar(
      to_ball.norm(), rcss::geometry::deg_to_rad(model().relative_angle(state, state.ball.position)));
  if (!reach.can_catch(relative, kCatchInsideMargin)) {
    return {};
  }
  last_catch_cycle_ = state.cycle;
  return body_vote(rcss::commands::Catch{reach.catch_direction(relative)}, 1.0);
}

}  // namespace hamr::agent::controller::behaviors
