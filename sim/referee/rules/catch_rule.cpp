#include "sim/referee/rules/catch_rule.hpp"

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

void call_catch_fault(Referee& referee, rcss::Side side) {
  world::World& world = referee.world();
  Eigen::Vector2d pos = pitch_areas::truncate_to_pitch(world.ball.pos);
  pos = pitch_areas::move_out_of_penalty(side, pos);
  world.ball_holder.reset();
  referee.place_ball_and_change_mode(
      modes::for_side(side, PlayMode::CatchFaultL, PlayMode::CatchFaultR), pos);
}

bool outside_own_area(const world::World& world, rcss::Side side) {
  return !modes::is_goal_or_over(world.play_mode) &&
         !pitch_areas::in_penalty_area(side, world.ball.pos, world.params.ball_size);
}

}  // namespace

void CatchRule::on_catch(Referee& referee, const world::Player& goalie) {
  const world::World& world = referee.world();
  if (modes::is_penalty_shoot_out(world.play_mode) || world.play_mode != PlayMode::PlayOn) {
    return;  // a shoot-out, or BackPassRule already called the back pass
  }
  if (outside_own_area(world, goalie.side)) {
    call_catch_fault(referee, goalie.side);
    return;
  }
  referee.award_free_kick(goalie.side, world.ball.pos);
}

void CatchRule::on_punch(Referee& referee, const world::Player& goalie) {
  const world::World& world = referee.world();
  if (world.play_mode == PlayMode::PlayOn && outside_own_area(world, goalie.side)) {
    call_catch_fault(referee, goalie.side);
  }
}

void CatchRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm)) {
    return;
  }
  if (pm == PlayMode::CatchFaultL || pm == PlayMode::CatchFaultR) {
    const rcss::Side offender = pm == PlayMode::CatchFaultL ? rcss::Side::Left : rcss::Side::Right;
    ++after_fault_;
    if (after_fault_ > world::kStoppageWait - world::kClearTime) {
      referee.clear_players_from_ball(offender);
    }
    if (after_fault_ > world::kStoppageWait) {
      referee.change_play_mode(
          modes::for_side(rcss::opposite(offender), PlayMode::FreeKickL, PlayMode::FreeKickR));
    }
    return;
  }
  if (world.ball_holder) {
    const rcss::Side side = world.players[*world.ball_holder].side;
    if (outside_own_area(world, side)) {
      call_catch_fault(referee, side);
    }
  }
}

void CatchRule::on_play_mode_change(Referee& referee, PlayMode mode) {
  if (mode == PlayMode::CatchFaultL || mode == PlayMode::CatchFaultR) {
    referee.world().ball_holder.reset();
    after_fault_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
