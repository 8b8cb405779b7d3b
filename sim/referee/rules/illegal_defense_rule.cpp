#include "sim/referee/rules/illegal_defense_rule.hpp"

#include <cmath>

#include "sim/referee/modes.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

bool in_use(const world::World& world) { return world.params.illegal_defense_number > 0; }

}  // namespace

void IllegalDefenseRule::on_kick(Referee& referee, const world::Player& kicker) {
  const world::World& world = referee.world();
  if (!in_use(world)) {
    return;
  }
  // Both sides kicking in one cycle: nobody counts as the attacker.
  if (last_kick_time_ == world.time &&
      (!last_kicker_side_ || *last_kicker_side_ != kicker.side)) {
    last_kicker_side_.reset();
    return;
  }
  last_kick_time_ = world.time;
  last_kicker_side_ = kicker.side;
}

void IllegalDefenseRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  on_kick(referee, tackler);
}

void IllegalDefenseRule::analyse(Referee& referee) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!in_use(world) || modes::is_penalty_shoot_out(pm)) {
    return;
  }
  if (pm == PlayMode::IllegalDefenseL || pm == PlayMode::IllegalDefenseR) {
    const rcss::Side offender =
        pm == PlayMode::IllegalDefenseL ? rcss::Side::Left : rcss::Side::Right;
    ++after_call_;
    if (after_call_ > world::kStoppageWait - world::kClearTime) {
      referee.clear_players_from_ball(offender);
    }
    if (after_call_ > world::kStoppageWait) {
      referee.change_play_mode(
          modes::for_side(rcss::opposite(offender), PlayMode::FreeKickL, PlayMode::FreeKickR));
    }
    return;
  }
  if (pm != PlayMode::PlayOn) {
    return;
  }
  const rcss::params::ServerParams& p = world.params;
  const double depth = world::kPitchHalfLength - p.illegal_defense_dist_x;
  const double half_width = p.illegal_defense_width * 0.5;
  int left = 0;
  int right = 0;
  for (world::Player& player : world.players) {
    if (!player.connected || player.sent_off) continue;
    const double s = rcss::sign(player.side);
    const rcss::Side attacker = rcss::opposite(player.side);
    if (last_kicker_side_ == attacker && world.ball.pos.x() * s < 0.0 &&
        player.pos.x() * s < -depth && std::fabs(player.pos.y()) < half_width) {
      ++(player.side == rcss::Side::Left ? left : right);
      player.state |= world::state_bits::kIllegalDefense;
    }
  }
  const auto update = [&](rcss::Side side, int count, int& counter) {
    if (count >= p.illegal_defense_number) {
      ++counter;
      return;
    }
    counter = 0;
    for (world::Player& player : world.players) {
      if (player.side == side) player.state &= ~world::state_bits::kIllegalDefense;
    }
  };
  update(rcss::Side::Left, left, left_counter_);
  update(rcss::Side::Right, right, right_counter_);
  for (const rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    int& counter = side == rcss::Side::Left ? left_counter_ : right_counter_;
    if (counter < p.illegal_defense_duration) continue;
    counter = 0;
    after_call_ = 0;
    world.ball_holder.reset();
    const double x = -41.5 * rcss::sign(side);
    referee.place_ball_and_change_mode(
        modes::for_side(side, PlayMode::IllegalDefenseL, PlayMode::IllegalDefenseR), {x, 0.0});
    return;
  }
}

void IllegalDefenseRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode == PlayMode::IllegalDefenseL || mode == PlayMode::IllegalDefenseR) {
    after_call_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
