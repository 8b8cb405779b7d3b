#include "sim/referee/rules/offside_rule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

}  // namespace

void OffsideRule::on_kick(Referee& referee, const world::Player& kicker) {
  mark(referee, kicker, referee.world().ball.accel.norm());
}

void OffsideRule::on_failed_kick(Referee& referee, const world::Player& kicker) {
  check_attempt(referee, kicker);
}

void OffsideRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  mark(referee, tackler, referee.world().ball.accel.norm());
}

void OffsideRule::on_failed_tackle(Referee& referee, const world::Player& tackler, bool) {
  check_attempt(referee, tackler);
}

void OffsideRule::on_touch(Referee& referee, const world::Player& player) {
  mark(referee, player, 0.0);
}

void OffsideRule::check_attempt(Referee& referee, const world::Player& kicker) {
  const world::World& world = referee.world();
  if (!world.params.use_offside) {
    return;
  }
  const double area = world.params.offside_active_area_size;
  for (const Candidate& c : candidates_) {
    if (c.player == &kicker && (kicker.pos - world.ball.pos).squaredNorm() < area * area) {
      offside_pos_ = c.pos;
      call_offside(referee);
      return;
    }
  }
}

void OffsideRule::mark(Referee& referee, const world::Player& kicker, double accel) {
  const world::World& world = referee.world();
  if (!world.params.use_offside) {
    return;
  }
  // Two players playing the ball in the same instant: nobody is the passer.
  if (last_kick_time_ == world.time && last_kick_stoppage_ == world.stoppage_time) {
    last_kicker_side_.reset();
    candidates_.clear();
    return;
  }
  if (last_kick_time_ != world.time) {
    last_kick_accel_ = 0.0;
  }
  last_kick_time_ = world.time;
  last_kick_stoppage_ = world.stoppage_time;
  if (last_kick_accel_ < accel) {
    last_kicker_side_ = kicker.side;
    last_kick_accel_ = accel;
  }
  for (const Candidate& c : candidates_) {
    if (c.player == &kicker) {
      offside_pos_ = c.pos;
      call_offside(referee);
      return;
    }
  }
  candidates_.clear();
  const PlayMode pm = world.play_mode;
  if (modes::is_goal_kick(pm) || pm == PlayMode::KickInL || pm == PlayMode::KickInR ||
      pm == PlayMode::CornerKickL || pm == PlayMode::CornerKickR) {
    return;
  }
  // In the attacking frame of the kicker (x towards the opponent's goal).
  const double s = rcss::sign(kicker.side);
  double first = 0.0;
  double second = 0.0;
  for (const world::Player& p : world.players) {
    if (!p.in_play() || p.side == kicker.side) continue;
    const double x = p.pos.x() * s;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, world.ball.pos.x() * s);
  for (const world::Player& p : world.players) {
    if (!p.in_play() || p.side != kicker.side || p.unum == kicker.unum) continue;
    if (p.pos.x() * s > line) {
      candidates_.push_back({&p, Eigen::Vector2d(line * s, p.pos.y())});
    }
  }
}

void OffsideRule::call_offside(Referee& referee) {
  const world::World& world = referee.world();
  if (modes::is_penalty_shoot_out(world.play_mode) || !last_kicker_side_) {
    return;
  }
  const double inset_x = world::kPitchHalfLength - world.params.ckick_margin;
  const double inset_y = world::kPitchHalfWidth - world.params.ckick_margin;
  const double corner_x = world::kPitchHalfLength - world::kGoalAreaLength;
  const double corner_y = (offside_pos_.y() > 0.0 ? 1.0 : -1.0) * world::kGoalAreaHalfWidth;
  Eigen::Vector2d pos = offside_pos_;
  if (offside_pos_.x() > world::kPitchHalfLength ||
      pitch_areas::in_goal_area(rcss::Side::Right, offside_pos_)) {
    pos = {corner_x, corner_y};
  } else if (offside_pos_.x() < -world::kPitchHalfLength ||
             pitch_areas::in_goal_area(rcss::Side::Left, offside_pos_)) {
    pos = {-corner_x, corner_y};
  } else if (std::fabs(pos.x()) > inset_x || std::fabs(pos.y()) > inset_y) {
    pos = {std::clamp(pos.x(), -inset_x, inset_x), std::clamp(pos.y(), -inset_y, inset_y)};
  }
  const rcss::Side offender = *last_kicker_side_;
  candidates_.clear();
  after_offside_ = 0;
  offside_pos_ = pos;
  referee.place_ball_and_change_mode(
      modes::for_side(offender, PlayMode::OffsideL, PlayMode::OffsideR), pos);
  referee.place_players_in_field();
}

void OffsideRule::keep_offenders_back(Referee& referee) {
  world::World& world = referee.world();
  const rcss::Side offender =
      world.play_mode == PlayMode::OffsideL ? rcss::Side::Left : rcss::Side::Right;
  const double s = rcss::sign(offender);
  const double area = world.params.offside_active_area_size;
  for (world::Player& p : world.players) {
    if (!p.in_play() || p.side != offender) continue;
    Eigen::Vector2d d = p.pos - offside_pos_;
    if (d.norm() < area) {
      if (d.norm() < 1.0e-10) d = Eigen::Vector2d(-s, 0.0);
      p.pos = offside_pos_ + d.normalized() * area;
    }
    if (p.pos.x() * s > offside_pos_.x() * s) {
      p.pos.x() = offside_pos_.x() - s * world.params.offside_kick_margin;
    }
  }
}

void OffsideRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!world.params.use_offside || modes::is_penalty_shoot_out(pm)) {
    return;
  }
  if (pm == PlayMode::OffsideL || pm == PlayMode::OffsideR) {
    const rcss::Side offender = pm == PlayMode::OffsideL ? rcss::Side::Left : rcss::Side::Right;
    ++after_offside_;
    if (after_offside_ > world::kStoppageWait - world::kClearTime) {
      referee.clear_players_from_ball(offender);
    }
    keep_offenders_back(referee);
    if (after_offside_ > world::kStoppageWait) {
      referee.change_play_mode(
          modes::for_side(rcss::opposite(offender), PlayMode::FreeKickL, PlayMode::FreeKickR));
    }
    return;
  }
  if (pm != PlayMode::PlayOn) {
    candidates_.clear();
  }
}

void OffsideRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode != PlayMode::PlayOn) {
    candidates_.clear();
  }
}

}  // namespace hamr::sim::referee::rules
