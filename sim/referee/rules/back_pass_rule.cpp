#include "sim/referee/rules/back_pass_rule.hpp"

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

}  // namespace

void BackPassRule::note_kick(Referee& referee, const world::Player& kicker) {
  (kicker.side == rcss::Side::Left ? left_touched_ : right_touched_) = true;
  if (left_touched_ && right_touched_) {
    last_passer_ = nullptr;
    before_last_passer_ = nullptr;
    return;
  }
  if (last_passer_ != &kicker) {
    before_last_passer_ = last_passer_;
    last_passer_ = &kicker;
  }
  last_pass_time_ = referee.world().time;
}

void BackPassRule::on_kick(Referee& referee, const world::Player& kicker) {
  note_kick(referee, kicker);
}

void BackPassRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  note_kick(referee, tackler);
}

void BackPassRule::on_touch(Referee&, const world::Player& player) {
  (player.side == rcss::Side::Left ? left_touched_ : right_touched_) = true;
  if (left_touched_ && right_touched_) {
    last_passer_ = nullptr;
    before_last_passer_ = nullptr;
  }
}

void BackPassRule::on_catch(Referee& referee, const world::Player& goalie) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm) ||
      (!modes::is_goal_or_over(pm) &&
       !pitch_areas::in_penalty_area(goalie.side, world.ball.pos, world.params.ball_size))) {
    return;  // CatchRule calls the catch fault
  }
  if (world.params.back_passes && !modes::is_goal_or_over(pm) && last_passer_ != nullptr &&
      last_passer_->side == goalie.side) {
    const bool won_back = last_passer_ == &goalie && before_last_passer_ != nullptr &&
                          before_last_passer_->side != goalie.side;
    const bool same_instant =
        world.time == last_pass_time_ &&
        (before_last_passer_ == nullptr || before_last_passer_->side != goalie.side);
    if (!won_back && !same_instant) {
      world.player(last_passer_->side, last_passer_->unum).state |= world::state_bits::kBackPass;
      call_back_pass(referee, goalie.side);
      return;
    }
  }
  last_passer_ = nullptr;
  before_last_passer_ = nullptr;
}

void BackPassRule::on_punch(Referee& referee, const world::Player& goalie) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm) ||
      (!modes::is_goal_or_over(pm) &&
       !pitch_areas::in_penalty_area(goalie.side, world.ball.pos, world.params.ball_size))) {
    return;
  }
  if (!modes::is_goal_or_over(pm) && world.time != last_pass_time_ && last_passer_ != nullptr &&
      last_passer_->side == goalie.side && world.params.back_passes) {
    const bool won_back = last_passer_ == &goalie && before_last_passer_ != nullptr &&
                          before_last_passer_->side != goalie.side;
    if (!won_back) {
      world.player(last_passer_->side, last_passer_->unum).state |= world::state_bits::kBackPass;
      call_back_pass(referee, goalie.side);
    }
    return;
  }
  last_passer_ = nullptr;
  before_last_passer_ = nullptr;
}

void BackPassRule::call_back_pass(Referee& referee, rcss::Side side) {
  Eigen::Vector2d pos = pitch_areas::truncate_to_pitch(referee.world().ball.pos);
  pos = pitch_areas::move_out_of_goal_area(side, pos);
  last_passer_ = nullptr;
  after_back_pass_ = 0;
  referee.place_ball_and_change_mode(modes::for_side(side, PlayMode::BackPassL, PlayMode::BackPassR),
                                     pos);
}

void BackPassRule::analyse(Referee& referee) {
  left_touched_ = false;
  right_touched_ = false;
  const PlayMode pm = referee.world().play_mode;
  if (pm != PlayMode::BackPassL && pm != PlayMode::BackPassR) {
    return;
  }
  const rcss::Side offender = pm == PlayMode::BackPassL ? rcss::Side::Left : rcss::Side::Right;
  ++after_back_pass_;
  if (after_back_pass_ > world::kStoppageWait - world::kClearTime) {
    referee.clear_players_from_ball(offender);
  }
  if (after_back_pass_ > world::kStoppageWait) {
    referee.change_play_mode(modes::for_side(rcss::opposite(offender), PlayMode::IndirectFreeKickL,
                                             PlayMode::IndirectFreeKickR));
  }
}

void BackPassRule::on_play_mode_change(Referee& referee, PlayMode mode) {
  if (mode != PlayMode::PlayOn) {
    last_passer_ = nullptr;
    before_last_passer_ = nullptr;
  }
  if (mode == PlayMode::BackPassL || mode == PlayMode::BackPassR) {
    referee.world().ball_holder.reset();
    after_back_pass_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
