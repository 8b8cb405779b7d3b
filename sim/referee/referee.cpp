#include "sim/referee/referee.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/rules/back_pass_rule.hpp"
#include "sim/referee/rules/ball_stuck_rule.hpp"
#include "sim/referee/rules/catch_rule.hpp"
#include "sim/referee/rules/foul_rule.hpp"
#include "sim/referee/rules/free_kick_fault_rule.hpp"
#include "sim/referee/rules/goal_rule.hpp"
#include "sim/referee/rules/illegal_defense_rule.hpp"
#include "sim/referee/rules/kick_off_rule.hpp"
#include "sim/referee/rules/offside_rule.hpp"
#include "sim/referee/rules/out_of_bounds_rule.hpp"
#include "sim/referee/rules/penalty_rule.hpp"
#include "sim/referee/rules/play_on_rule.hpp"
#include "sim/referee/rules/set_play_clearance_rule.hpp"
#include "sim/referee/rules/set_play_timeout_rule.hpp"
#include "sim/referee/rules/time_rule.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee {

namespace {

using rcss::PlayMode;

std::optional<rcss::Side> set_play_side_of(PlayMode mode, std::optional<rcss::Side> current) {
  switch (mode) {
    case PlayMode::KickOffL:
    case PlayMode::KickInL:
    case PlayMode::FreeKickL:
    case PlayMode::IndirectFreeKickL:
    case PlayMode::CornerKickL:
    case PlayMode::GoalKickL:
    case PlayMode::IllegalDefenseR:
      return rcss::Side::Left;
    case PlayMode::KickOffR:
    case PlayMode::KickInR:
    case PlayMode::FreeKickR:
    case PlayMode::IndirectFreeKickR:
    case PlayMode::CornerKickR:
    case PlayMode::GoalKickR:
    case PlayMode::IllegalDefenseL:
      return rcss::Side::Right;
    case PlayMode::OffsideL:
    case PlayMode::FoulChargeL:
    case PlayMode::BackPassL:
    case PlayMode::FreeKickFaultL:
    case PlayMode::CatchFaultL:
    case PlayMode::GoalL:
      return rcss::Side::Right;
    case PlayMode::OffsideR:
    case PlayMode::FoulChargeR:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultR:
    case PlayMode::GoalR:
      return rcss::Side::Left;
    case PlayMode::DropBall:
      return std::nullopt;
    default:
      return current;
  }
}

bool is_penalty_shoot_out(PlayMode mode) {
  return mode >= PlayMode::PenaltySetupL && mode <= PlayMode::PenaltyScoreR;
}

double player_size(const world::World& world, const world::Player& player) {
  return world.type_of(player).player_size;
}

}  // namespace

Referee::Referee(world::World& world, RefereeListener& listener)
    : Referee(world, listener, default_rules()) {}

Referee::Referee(world::World& world, RefereeListener& listener,
                 std::vector<std::unique_ptr<Rule>> rules)
    : world_(world), listener_(listener), rules_(std::move(rules)) {}

Referee::~Referee() = default;

std::vector<std::unique_ptr<Rule>> Referee::default_rules() {
  std::vector<std::unique_ptr<Rule>> rules;
  rules.push_back(std::make_unique<rules::TimeRule>());
  rules.push_back(std::make_unique<rules::BallStuckRule>());
  rules.push_back(std::make_unique<rules::KickOffRule>());
  rules.push_back(std::make_unique<rules::OffsideRule>());
  rules.push_back(std::make_unique<rules::FreeKickFaultRule>());
  rules.push_back(std::make_unique<rules::SetPlayClearanceRule>());
  rules.push_back(std::make_unique<rules::PlayOnRule>());
  rules.push_back(std::make_unique<rules::SetPlayTimeoutRule>());
  rules.push_back(std::make_unique<rules::GoalRule>());
  rules.push_back(std::make_unique<rules::OutOfBoundsRule>());
  rules.push_back(std::make_unique<rules::BackPassRule>());
  rules.push_back(std::make_unique<rules::CatchRule>());
  rules.push_back(std::make_unique<rules::FoulRule>());
  rules.push_back(std::make_unique<rules::IllegalDefenseRule>());
  rules.push_back(std::make_unique<rules::PenaltyRule>());
  return rules;
}

bool Referee::enabled() const { return !world_.params.coach || world_.params.coach_w_referee; }

void Referee::kick_taken(const world::Player& kicker) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_kick(*this, kicker);
}

void Referee::failed_kick_taken(const world::Player& kicker) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_failed_kick(*this, kicker);
}

void Referee::tackle_taken(const world::Player& tackler, bool foul) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_tackle(*this, tackler, foul);
}

void Referee::failed_tackle_taken(const world::Player& tackler, bool foul) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_failed_tackle(*this, tackler, foul);
}

void Referee::ball_caught(const world::Player& goalie) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_catch(*this, goalie);
}

void Referee::ball_punched(const world::Player& goalie) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_punch(*this, goalie);
}

void Referee::ball_touched(const world::Player& player) {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->on_touch(*this, player);
}

void Referee::analyse() {
  if (!enabled()) return;
  for (const auto& rule : rules_) rule->analyse(*this);
}

void Referee::change_play_mode(PlayMode mode) {
  world_.play_mode = mode;
  if (enabled()) {
    for (const auto& rule : rules_) rule->on_play_mode_change(*this, mode);
  }
  set_play_side_ = set_play_side_of(mode, set_play_side_);
  if (mode != PlayMode::GoalL && mode != PlayMode::GoalR) {
    announce(rcss::to_string(mode));
  }
  listener_.play_mode_changed(mode);
}

void Referee::announce(std::string_view message) { listener_.announce(message); }

void Referee::award_goal(rcss::Side side) {
  world::Team& team = world_.team(side);
  ++team.score;
  listener_.score_changed();
  announce(fmt::format("goal_{}_{}", rcss::side_char(side), team.score));
}

void Referee::record_penalty(rcss::Side side, bool scored) {
  world::Team& team = world_.team(side);
  ++(scored ? team.penalty_scored : team.penalty_missed);
  listener_.score_changed();
}

void Referee::player_type_changed(const world::Player& player) {
  listener_.player_type_changed(player.side, player.unum, player.type);
}

void Referee::place_ball(const Eigen::Vector2d& pos) {
  world_.ball_holder.reset();
  world_.ball.pos = pos;
  world_.ball.vel.setZero();
  world_.ball.accel.setZero();
}

void Referee::place_ball_and_change_mode(PlayMode mode, const Eigen::Vector2d& pos) {
  place_ball(pos);
  if (is_penalty_shoot_out(world_.play_mode) &&
      (mode == PlayMode::PlayOn || mode == PlayMode::DropBall)) {
    return;
  }
  change_play_mode(mode);
}

void Referee::clear_players_from_ball(std::optional<rcss::Side> side) {
  const PlayMode pm = world_.play_mode;
  const Eigen::Vector2d ball = world_.ball.pos;
  const bool short_clear =
      pm == PlayMode::IllegalDefenseL || pm == PlayMode::IllegalDefenseR ||
      pm == PlayMode::BackPassL || pm == PlayMode::BackPassR ||
      ((pm == PlayMode::FoulChargeL || pm == PlayMode::FoulPushL) &&
       pitch_areas::in_penalty_area(rcss::Side::Left, ball, world_.params.ball_size)) ||
      ((pm == PlayMode::FoulChargeR || pm == PlayMode::FoulPushR) &&
       pitch_areas::in_penalty_area(rcss::Side::Right, ball, world_.params.ball_size));
  const double clear_dist = short_clear ? world::kGoalAreaLength : world::kKickOffClearDistance;
  const bool indirect = pm == PlayMode::BackPassL || pm == PlayMode::BackPassR ||
                        pm == PlayMode::FoulChargeL || pm == PlayMode::FoulChargeR ||
                        pm == PlayMode::FoulPushL || pm == PlayMode::FoulPushR ||
                        pm == PlayMode::IndirectFreeKickL || pm == PlayMode::IndirectFreeKickR;
  const double max_x = world::kPitchHalfLength + world::kPitchMargin;
  const double max_y = world::kPitchHalfWidth + world::kPitchMargin;
  const bool ball_at_corner = std::fabs(ball.x()) > max_x - clear_dist &&
                              std::fabs(ball.y()) > max_y - clear_dist;
  const auto rotate_half_turn = [&](const Eigen::Vector2d& p) { return ball - (p - ball); };

  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (world::Player& p : world_.players) {
      if (!p.connected || p.sent_off || (side && p.side != *side)) continue;
      if (indirect && std::fabs(p.pos.x()) >= world::kPitchHalfLength) continue;
      const double r = clear_dist + player_size(world_, p);
      if ((p.pos - ball).norm() >= r) continue;
      Eigen::Vector2d dir = p.pos - ball;
      if (dir.norm() < 1.0e-10) dir = Eigen::Vector2d(-rcss::sign(p.side), 0.0);
      Eigen::Vector2d new_pos = ball + dir.normalized() * (r + 1.0e-5);
      if (ball_at_corner && std::fabs(new_pos.x()) > world::kPitchHalfLength &&
          std::fabs(new_pos.y()) > world::kPitchHalfWidth) {
        new_pos = rotate_half_turn(new_pos);
      }
      if (indirect && std::fabs(new_pos.x()) > world::kPitchHalfLength) {
        const double tangent = (new_pos.y() - ball.y()) / (new_pos.x() - ball.x());
        new_pos.x() = world::kPitchHalfLength * (new_pos.x() > 0.0 ? 1.0 : -1.0);
        new_pos.y() = ball.y() + tangent * (new_pos.x() - ball.x());
      }
      if (std::fabs(new_pos.x()) > max_x) {
        const double theta = std::acos(std::clamp((max_x - std::fabs(ball.x())) / r, -1.0, 1.0));
        const double dy = std::fabs(r * std::sin(theta));
        new_pos.x() = new_pos.x() < 0.0 ? -max_x : max_x;
        new_pos.y() = ball.y() + (new_pos.y() < ball.y() ? -dy - 1.0e-5 : dy + 1.0e-5);
      }
      if (std::fabs(new_pos.y()) > max_y) {
        const double theta = std::acos(std::clamp((max_y - std::fabs(ball.y())) / r, -1.0, 1.0));
        const double dx = std::fabs(r * std::sin(theta));
        new_pos.x() = ball.x() + (new_pos.x() < ball.x() ? -dx - 1.0e-5 : dx + 1.0e-5);
        new_pos.y() = new_pos.y() < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(new_pos.x()) > max_x || std::fabs(new_pos.y()) > max_y) {
        new_pos = rotate_half_turn(new_pos);
      }
      p.pos = new_pos;
      moved = true;
    }
    if (!moved) break;
  }
}

void Referee::place_players_in_field() {
  const double max_x = world::kPitchHalfLength + world::kPitchMargin;
  const double max_y = world::kPitchHalfWidth + world::kPitchMargin;
  for (world::Player& p : world_.players) {
    if (!p.connected || p.sent_off) continue;
    p.pos.x() = std::clamp(p.pos.x(), -max_x, max_x);
    p.pos.y() = std::clamp(p.pos.y(), -max_y, max_y);
  }
}

void Referee::place_players_in_their_field() {
  const bool kick_off_offside =
      world_.params.forbid_kick_off_offside &&
      (world_.play_mode == PlayMode::KickOffL || world_.play_mode == PlayMode::KickOffR);
  std::uniform_real_distribution<double> half_x(0.0, world::kPitchHalfLength);
  std::uniform_real_distribution<double> any_y(-world::kPitchHalfWidth, world::kPitchHalfWidth);
  for (world::Player& p : world_.players) {
    if (!p.connected || p.sent_off) continue;
    const double s = rcss::sign(p.side);
    const double size = player_size(world_, p);
    if (p.pos.x() * s > 0.0) {
      if (kick_off_offside) {
        p.pos.x() = -size * s;
      } else {
        const double x = half_x(world_.rng);
        p.pos = {-x * s, any_y(world_.rng)};
      }
    }
    if (set_play_side_ != p.side) {
      const double r = world::kKickOffClearDistance + size;
      if (p.pos.norm() < r) {
        Eigen::Vector2d dir = p.pos;
        if (dir.norm() < 1.0e-10) dir = Eigen::Vector2d(-s, 0.0);
        p.pos = dir.normalized() * r;
      }
    }
  }
}

void Referee::drop_ball(const Eigen::Vector2d& pos) {
  Eigen::Vector2d at = pitch_areas::truncate_to_pitch(pos);
  at = pitch_areas::move_out_of_penalty(std::nullopt, at);
  place_ball_and_change_mode(PlayMode::DropBall, at);
  place_players_in_field();
  if (!is_penalty_shoot_out(world_.play_mode)) {
    change_play_mode(PlayMode::PlayOn);
  }
}

void Referee::award_free_kick(rcss::Side side, const Eigen::Vector2d& pos) {
  Eigen::Vector2d at = pitch_areas::truncate_to_pitch(pos);
  at = pitch_areas::move_out_of_penalty(rcss::opposite(side), at);
  place_ball_and_change_mode(side == rcss::Side::Left ? PlayMode::FreeKickL : PlayMode::FreeKickR,
                             at);
}

void Referee::award_goal_kick(rcss::Side side, const Eigen::Vector2d& pos) {
  const double y = pos.y() > 0.0 ? world::kGoalAreaHalfWidth : -world::kGoalAreaHalfWidth;
  const double x = -rcss::sign(side) * (world::kPitchHalfLength - world::kGoalAreaLength);
  place_ball_and_change_mode(side == rcss::Side::Left ? PlayMode::GoalKickL : PlayMode::GoalKickR,
                             {x, y});
}

void Referee::award_kick_in(rcss::Side side, const Eigen::Vector2d& pos) {
  place_ball_and_change_mode(side == rcss::Side::Left ? PlayMode::KickInL : PlayMode::KickInR,
                             pitch_areas::truncate_to_pitch(pos));
}

void Referee::award_corner_kick(rcss::Side side, const Eigen::Vector2d& pos) {
  const double margin = world_.params.ckick_margin;
  const double y = pos.y() > 0.0 ? world::kPitchHalfWidth - margin : -world::kPitchHalfWidth + margin;
  const double x = rcss::sign(side) * (world::kPitchHalfLength - margin);
  place_ball_and_change_mode(
      side == rcss::Side::Left ? PlayMode::CornerKickL : PlayMode::CornerKickR, {x, y});
}

void Referee::yellow_card(world::Player& player) {
  announce(fmt::format("yellow_card_{}_{}", rcss::side_char(player.side), player.unum));
  if (player.card == world::Card::Yellow) {
    red_card(player);
    return;
  }
  player.card = world::Card::Yellow;
  player.state |= world::state_bits::kYellowCard;
}

void Referee::red_card(world::Player& player) {
  announce(fmt::format("red_card_{}_{}", rcss::side_char(player.side), player.unum));
  player.card = world::Card::Red;
  player.sent_off = true;
  if (world_.ball_holder == world::World::index_of(player.side, player.unum)) {
    world_.ball_holder.reset();
  }
  player.state = (player.state & ~world::state_bits::kYellowCard) | world::state_bits::kRedCard;
  player.state &= ~world::state_bits::kEnabled;
  player.pos = world::off_pitch_position(rcss::sign(player.side), player.unum);
  player.vel.setZero();
  player.accel.setZero();
}

}  // namespace hamr::sim::referee
