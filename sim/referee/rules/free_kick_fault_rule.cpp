#include "sim/referee/rules/free_kick_fault_rule.hpp"

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

// Mutable access to the slot of `player` (hooks receive const players).
world::Player& slot_of(world::World& world, const world::Player& player) {
  return world.player(player.side, player.unum);
}

}  // namespace

void FreeKickFaultRule::on_kick(Referee& referee, const world::Player& kicker) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm) || pm == PlayMode::OffsideL || pm == PlayMode::OffsideR) {
    return;
  }
  if (modes::is_goal_kick(pm)) {
    const rcss::Side taking = pm == PlayMode::GoalKickL ? rcss::Side::Left : rcss::Side::Right;
    if (kicker.side != taking) {
      taker_ = nullptr;
      return;
    }
    if (taker_ == &kicker && taker_dashes_ != kicker.counts.dash && world.params.free_kick_faults) {
      call_fault(referee, kicker.side);
      return;
    }
    taker_ = &kicker;
    taker_dashes_ = kicker.counts.dash;
    return;
  }
  if (pm != PlayMode::PlayOn) {
    taker_ = &kicker;
    taker_dashes_ = kicker.counts.dash;
    return;
  }
  check_taker(referee, kicker);
}

void FreeKickFaultRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  on_kick(referee, tackler);
}

void FreeKickFaultRule::on_touch(Referee& referee, const world::Player& player) {
  const PlayMode pm = referee.world().play_mode;
  if ((pm == PlayMode::GoalKickL && player.side != rcss::Side::Left) ||
      (pm == PlayMode::GoalKickR && player.side != rcss::Side::Right)) {
    taker_ = nullptr;
    return;
  }
  check_taker(referee, player);
}

void FreeKickFaultRule::check_taker(Referee& referee, const world::Player& player) {
  if (taker_ == nullptr) {
    return;
  }
  if (taker_ != &player || !referee.world().params.free_kick_faults) {
    taker_ = nullptr;
    return;
  }
  if (player.counts.dash > taker_dashes_) {
    call_fault(referee, player.side);
  }
}

void FreeKickFaultRule::call_fault(Referee& referee, rcss::Side side) {
  world::World& world = referee.world();
  slot_of(world, *taker_).state |= world::state_bits::kFreeKickFault;
  Eigen::Vector2d pos = pitch_areas::truncate_to_pitch(world.ball.pos);
  pos = pitch_areas::move_out_of_penalty(side, pos);
  after_fault_ = 0;
  referee.place_ball_and_change_mode(
      modes::for_side(side, PlayMode::FreeKickFaultL, PlayMode::FreeKickFaultR), pos);
}

void FreeKickFaultRule::analyse(Referee& referee) {
  const PlayMode pm = referee.world().play_mode;
  if (pm != PlayMode::FreeKickFaultL && pm != PlayMode::FreeKickFaultR) {
    return;
  }
  const rcss::Side offender = pm == PlayMode::FreeKickFaultL ? rcss::Side::Left : rcss::Side::Right;
  ++after_fault_;
  if (after_fault_ > world::kStoppageWait - world::kClearTime) {
    referee.clear_players_from_ball(offender);
  }
  if (after_fault_ > world::kStoppageWait) {
    referee.change_play_mode(
        modes::for_side(rcss::opposite(offender), PlayMode::FreeKickL, PlayMode::FreeKickR));
  }
}

void FreeKickFaultRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode != PlayMode::PlayOn) {
    taker_ = nullptr;
  }
  if (mode == PlayMode::FreeKickFaultL || mode == PlayMode::FreeKickFaultR) {
    after_fault_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
