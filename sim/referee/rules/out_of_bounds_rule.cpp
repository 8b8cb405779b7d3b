#include "sim/referee/rules/out_of_bounds_rule.hpp"

#include <cmath>

#include "sim/referee/modes.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

using rcss::PlayMode;

void OutOfBoundsRule::note(Referee& referee, const world::Player& player, double accel) {
  const world::World& world = referee.world();
  if (std::fabs(world.ball.pos.x()) > world::kPitchHalfLength + world.params.ball_size) {
    return;
  }
  if ((last_touched_time_ == world.time && last_touched_accel_ <= accel) ||
      last_touched_time_ < world.time) {
    last_touched_ = &player;
    last_touched_time_ = world.time;
    last_touched_accel_ = accel;
  }
}

void OutOfBoundsRule::on_kick(Referee& referee, const world::Player& kicker) {
  note(referee, kicker, referee.world().ball.accel.norm());
}

void OutOfBoundsRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  note(referee, tackler, referee.world().ball.accel.norm());
}

void OutOfBoundsRule::on_touch(Referee& referee, const world::Player& player) {
  note(referee, player, 0.0);
}

void OutOfBoundsRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm) || pm == PlayMode::GoalL || pm == PlayMode::GoalR ||
      pm == PlayMode::TimeOver) {
    return;
  }
  const Eigen::Vector2d ball = world.ball.pos;
  const double bs = world.params.ball_size;
  if (std::fabs(ball.x()) > world::kPitchHalfLength + bs) {
    // The goal line of the defending side: right goal for x > 0.
    const rcss::Side defender = ball.x() > 0.0 ? rcss::Side::Right : rcss::Side::Left;
    if (last_touched_ != nullptr && last_touched_->side == defender) {
      referee.award_corner_kick(rcss::opposite(defender), ball);
    } else if (!world.ball_holder) {
      referee.award_goal_kick(defender, ball);
    }
  } else if (std::fabs(ball.y()) > world::kPitchHalfWidth + bs) {
    if (last_touched_ == nullptr) {
      referee.drop_ball(ball);
    } else {
      referee.award_kick_in(rcss::opposite(last_touched_->side), ball);
    }
  }
}

void OutOfBoundsRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode != PlayMode::PlayOn) {
    last_touched_ = nullptr;
  }
}

}  // namespace hamr::sim::referee::rules
