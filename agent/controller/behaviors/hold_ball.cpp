#include "agent/controller/behaviors/hold_ball.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

Vote HoldBall::do_gen_action(const State& state) {
  const bool our_free_kick = (state.play_mode == rcss::PlayMode::FreeKickL ||
                              state.play_mode == rcss::PlayMode::FreeKickR) &&
                             mode_owner(state) == ModeOwner::Us;
  if (!state.self_goalie || !our_free_kick || !model().kickable(state) ||
      std::fabs(state.self_body_deg) <= 10.0) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, -state.self_body_deg)}, 0.5);
}

}  // namespace hamr::agent::controller::behaviors
