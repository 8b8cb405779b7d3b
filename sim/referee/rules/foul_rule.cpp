#include "sim/referee/rules/foul_rule.hpp"

#include <optional>

#include "sim/referee/foul_judge.hpp"
#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

}  // namespace

void FoulRule::on_tackle(Referee& referee, const world::Player& tackler, bool foul) {
  world::World& world = referee.world();
  if (modes::is_penalty_shoot_out(world.play_mode) || world.params.keepaway) {
    return;
  }
  const FoulVerdict verdict = judge_tackle(world, tackler, foul);
  if (!verdict.charge && !verdict.yellow && !verdict.red) {
    return;
  }
  Eigen::Vector2d pos = pitch_areas::truncate_to_pitch(tackler.pos);
  pos = pitch_areas::move_out_of_goal_area(std::nullopt, pos);
  pos = pitch_areas::move_out_of_penalty(rcss::opposite(tackler.side), pos);
  world.ball_holder.reset();
  after_foul_ = 0;
  referee.place_ball_and_change_mode(
      modes::for_side(tackler.side, PlayMode::FoulChargeL, PlayMode::FoulChargeR), pos);
  world::Player& offender = world.player(tackler.side, tackler.unum);
  if (verdict.red) {
    referee.red_card(offender);
  } else if (verdict.yellow) {
    referee.yellow_card(offender);
  }
}

void FoulRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  std::optional<rcss::Side> offender;
  if (pm == PlayMode::FoulChargeL || pm == PlayMode::FoulPushL) offender = rcss::Side::Left;
  if (pm == PlayMode::FoulChargeR || pm == PlayMode::FoulPushR) offender = rcss::Side::Right;
  if (!offender) {
    return;
  }
  ++after_foul_;
  if (after_foul_ > world::kStoppageWait - world::kClearTime) {
    referee.clear_players_from_ball(*offender);
  }
  if (after_foul_ > world::kStoppageWait) {
    const rcss::Side other = rcss::opposite(*offender);
    const bool indirect =
        pitch_areas::in_penalty_area(*offender, world.ball.pos, world.params.ball_size);
    referee.change_play_mode(indirect ? modes::for_side(other, PlayMode::IndirectFreeKickL,
                                                        PlayMode::IndirectFreeKickR)
                                      : modes::for_side(other, PlayMode::FreeKickL,
                                                        PlayMode::FreeKickR));
  }
}

void FoulRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode == PlayMode::FoulChargeL || mode == PlayMode::FoulChargeR ||
      mode == PlayMode::FoulPushL || mode == PlayMode::FoulPushR) {
    after_foul_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
