#include "agent/controller/behaviors/catch_ball.hpp"

#include "rcss/geometry/field.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

Vote CatchBall::do_gen_action(const State& state) {
  if (state.play_mode != rcss::PlayMode::PlayOn || !model().catchable(state) ||
      !rcss::geometry::in_penalty_area(rcss::Side::Left, state.ball.position)) {
    return {};
  }
  const auto& server = model().server();
  const double direction = std::clamp(model().relative_angle(state, state.ball.position),
                                      server.min_catch_angle, server.max_catch_angle);
  return body_vote(rcss::commands::Catch{direction}, 1.0);
}

}  // namespace hamr::agent::controller::behaviors
