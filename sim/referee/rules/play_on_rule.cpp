#include "sim/referee/rules/play_on_rule.hpp"

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"

namespace hamr::sim::referee::rules {

void PlayOnRule::on_kick(Referee& referee, const world::Player&) {
  if (modes::is_free_kick(referee.world().play_mode)) {
    referee.change_play_mode(rcss::PlayMode::PlayOn);
  }
}

void PlayOnRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  on_kick(referee, tackler);
}

void PlayOnRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const rcss::PlayMode pm = world.play_mode;
  if (modes::is_goal_kick(pm)) {
    if (!pitch_areas::in_penalty_area(std::nullopt, world.ball.pos, world.params.ball_size)) {
      referee.change_play_mode(rcss::PlayMode::PlayOn);
    }
    return;
  }
  if (modes::is_free_kick(pm) && (world.ball.vel.x() != 0.0 || world.ball.vel.y() != 0.0)) {
    referee.change_play_mode(rcss::PlayMode::PlayOn);
  }
}

}  // namespace hamr::sim::referee::rules
