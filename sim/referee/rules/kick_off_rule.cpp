#include "sim/referee/rules/kick_off_rule.hpp"

#include "sim/referee/referee.hpp"

namespace hamr::sim::referee::rules {

void KickOffRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  if (!world.params.use_offside || !world.params.forbid_kick_off_offside) {
    return;
  }
  const rcss::PlayMode pm = world.play_mode;
  if (pm == rcss::PlayMode::BeforeKickOff || pm == rcss::PlayMode::KickOffL ||
      pm == rcss::PlayMode::KickOffR) {
    referee.place_players_in_their_field();
  }
}

}  // namespace hamr::sim::referee::rules
