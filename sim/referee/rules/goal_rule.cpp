#include "sim/referee/rules/goal_rule.hpp"

#include <cmath>

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

}  // namespace

void GoalRule::note_touch(PlayMode mode, const world::Player& player) {
  if (mode == PlayMode::PlayOn && indirect_kicker_ != nullptr && indirect_kicker_ != &player) {
    indirect_kicker_ = nullptr;
    indirect_ = false;
  }
  if (indirect_) {
    indirect_kicker_ = &player;
  }
}

void GoalRule::on_kick(Referee& referee, const world::Player& kicker) {
  const world::World& world = referee.world();
  if (std::fabs(world.ball.pos.x()) <= world::kPitchHalfLength + world.params.ball_size) {
    note_touch(world.play_mode, kicker);
  }
}

void GoalRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  on_kick(referee, tackler);
}

void GoalRule::on_touch(Referee& referee, const world::Player& player) {
  on_kick(referee, player);
}

bool GoalRule::check_goal(Referee& referee) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (pm == PlayMode::GoalL || pm == PlayMode::GoalR || pm == PlayMode::TimeOver || indirect_ ||
      std::fabs(world.ball.pos.x()) <= world::kPitchHalfLength + world.params.ball_size) {
    return false;
  }
  const world::Player* holder =
      world.ball_holder ? &world.players[*world.ball_holder] : nullptr;
  for (const rcss::Side goal : {rcss::Side::Left, rcss::Side::Right}) {
    if ((holder != nullptr && holder->side != goal) || !pitch_areas::crossed_goal_line(goal, prev_ball_, world.ball.pos, world.params.ball_size,
                                        world.params.goal_width)) {
      continue;
    }
    const rcss::Side scorer = rcss::opposite(goal);
    referee.award_goal(scorer);
    after_goal_ = 0;
    referee.place_ball(world.ball.pos);
    referee.set_set_play_side(goal);
    const rcss::params::ServerParams& p = world.params;
    if (p.half_time >= 0 && p.golden_goal && world.time >= p.half_time_cycles() * p.nr_normal_halfs) {
      referee.change_play_mode(PlayMode::TimeOver);
    } else {
      referee.change_play_mode(modes::for_side(scorer, PlayMode::GoalL, PlayMode::GoalR));
    }
    return true;
  }
  return false;
}

void GoalRule::analyse(Referee& referee) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!modes::is_penalty_shoot_out(pm)) {
    if (pm == PlayMode::GoalL || pm == PlayMode::GoalR) {
      if (++after_goal_ > world::kAfterGoalWait) {
        const rcss::Side kicker = pm == PlayMode::GoalL ? rcss::Side::Right : rcss::Side::Left;
        referee.set_set_play_side(kicker);
        referee.place_ball_and_change_mode(
            modes::for_side(kicker, PlayMode::KickOffL, PlayMode::KickOffR), Eigen::Vector2d::Zero());
        referee.place_players_in_their_field();
      }
    } else {
      check_goal(referee);
    }
  }
  prev_ball_ = world.ball.pos;
}

void GoalRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode == PlayMode::IndirectFreeKickL || mode == PlayMode::IndirectFreeKickR) {
    indirect_kicker_ = nullptr;
    indirect_ = true;
  } else if (mode != PlayMode::PlayOn && mode != PlayMode::DropBall) {
    indirect_kicker_ = nullptr;
    indirect_ = false;
  }
}

}  // namespace hamr::sim::referee::rules
