#include "sim/referee/rules/set_play_clearance_rule.hpp"

#include <cmath>
#include <optional>

#include "sim/referee/modes.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

// Opponents out of the penalty area of the side taking the goal kick
// (rcssserver FreeKickRef::placePlayersForGoalkick).
void clear_penalty_area(Referee& referee, rcss::Side taking) {
  world::World& world = referee.world();
  const double s = rcss::sign(taking);  // the area is at x·s < 0
  for (world::Player& p : world.players) {
    if (!p.connected || p.sent_off || p.side == taking) continue;
    const double size = world.type_of(p).player_size;
    // The area enlarged by the player's size, in the frame where it lies at x < 0.
    const double x = p.pos.x() * s;
    const double left = -world::kPitchHalfLength - size;
    const double right = -world::kPitchHalfLength + world::kPenaltyAreaLength + size;
    const double half_width = world::kPenaltyAreaHalfWidth + size;
    if (x < left || x > right || std::fabs(p.pos.y()) > half_width) continue;
    const double to_left = x - left;
    const double to_right = right - x;
    const double to_side = half_width - std::fabs(p.pos.y());
    double new_x = x;
    double new_y = p.pos.y();
    if (to_right <= to_left && to_right <= to_side) {
      new_x = right;
    } else if (to_side <= to_left) {
      new_y = p.pos.y() > 0.0 ? half_width : -half_width;
    } else {
      new_x = left;
    }
    if (new_x <= -world::kPitchHalfLength) {
      new_x = right;
    }
    p.pos = {new_x * s, new_y};
  }
}

std::optional<rcss::Side> goal_kick_side(PlayMode mode) {
  if (mode == PlayMode::GoalKickL) return rcss::Side::Left;
  if (mode == PlayMode::GoalKickR) return rcss::Side::Right;
  return std::nullopt;
}

void retake_goal_kick(Referee& referee, const world::Player& player) {
  const std::optional<rcss::Side> taking = goal_kick_side(referee.world().play_mode);
  if (taking && player.side != *taking) {
    referee.award_goal_kick(*taking, referee.world().ball.pos);
  }
}

}  // namespace

void SetPlayClearanceRule::on_kick(Referee& referee, const world::Player& kicker) {
  retake_goal_kick(referee, kicker);
}

void SetPlayClearanceRule::on_tackle(Referee& referee, const world::Player& tackler, bool) {
  retake_goal_kick(referee, tackler);
}

void SetPlayClearanceRule::on_touch(Referee& referee, const world::Player& player) {
  retake_goal_kick(referee, player);
}

void SetPlayClearanceRule::analyse(Referee& referee) {
  const PlayMode pm = referee.world().play_mode;
  if (modes::is_penalty_shoot_out(pm) || rcss::is_stoppage(pm)) {
    return;
  }
  if (const std::optional<rcss::Side> taking = goal_kick_side(pm)) {
    clear_penalty_area(referee, *taking);
    referee.place_players_in_field();
    return;
  }
  referee.place_players_in_field();
  if (modes::is_free_kick(pm) && referee.set_play_side()) {
    referee.clear_players_from_ball(rcss::opposite(*referee.set_play_side()));
  }
}

void SetPlayClearanceRule::on_play_mode_change(Referee& referee, PlayMode mode) {
  if (modes::is_free_kick(mode) || modes::is_goal_kick(mode)) {
    const bool left = mode == PlayMode::KickOffL || mode == PlayMode::KickInL ||
                      mode == PlayMode::FreeKickL || mode == PlayMode::IndirectFreeKickL ||
                      mode == PlayMode::CornerKickL || mode == PlayMode::GoalKickL;
    referee.clear_players_from_ball(left ? rcss::Side::Right : rcss::Side::Left);
  } else if (mode == PlayMode::DropBall) {
    referee.clear_players_from_ball(std::nullopt);
  }
}

}  // namespace hamr::sim::referee::rules
