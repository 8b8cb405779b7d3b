#include "agent/controller/behaviors/teleport_to_pos.hpp"

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kTolerance = 0.5;

}  // namespace

bool TeleportToPos::move_allowed(rcss::PlayMode mode) {
  return mode == rcss::PlayMode::BeforeKickOff || mode == rcss::PlayMode::GoalL ||
         mode == rcss::PlayMode::GoalR;
}

Vote TeleportToPos::do_gen_action(const State& state) {
  if (!position_ || !move_allowed(state.play_mode) ||
      (*position_ - state.self().position).norm() <= kTolerance) {
    return {};
  }
  return body_vote(rcss::commands::Move{position_->x(), position_->y()}, 1.0);
}

}  // namespace hamr::agent::controller::behaviors
