// The player commands of Simulator (§2, §5.3–5.8): each takes effect on
// receipt the way rcssserver's Player methods do.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "sim/physics/model.hpp"
#include "sim/physics/random_draws.hpp"
#include "sim/physics/simulator.hpp"

namespace hamr::sim::physics {

using model::kDegToRad;
using model::kPi;

namespace {

// Ball position relative to the player, rotated into the frame of `angle`.
Eigen::Vector2d relative_to(const world::Player& player, const Eigen::Vector2d& point,
                            double angle) {
  const Eigen::Vector2d d = point - player.pos;
  const double c = std::cos(-angle);
  const double s = std::sin(-angle);
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

bool ignores_tackles(rcss::PlayMode mode) {
  return rcss::ignores_kicks(mode) && mode != rcss::PlayMode::CatchFaultL &&
         mode != rcss::PlayMode::CatchFaultR;
}

bool kickable(const world::World& world, const world::Player& player) {
  const double area = world.type_of(player).kickable_area(world.params);
  return (world.ball.pos - player.pos).squaredNorm() <= area * area;
}

// Visible angle of the view cone in radians (§3.1.1).
double visible_angle(const world::World& world, const world::Player& player) {
  const double base = world.params.visible_angle * kDegToRad;
  switch (player.view_width) {
    case world::ViewWidth::Narrow:
      return player.synch_see ? base * 2.0 / 3.0 : base / 2.0;
    case world::ViewWidth::Normal:
      return player.synch_see ? base * 4.0 / 3.0 : base;
    case world::ViewWidth::Wide:
      return base * 2.0;
  }
  return base;
}

}  // namespace

bool Simulator::body_slot_free(const world::Player& player) const {
  return player.connected && !player.sent_off && !player.body_command_done;
}

CommandResult Simulator::dash(world::Player& player, double power, double direction) {
  return dash_legs(player, LegDashCommand{power, direction}, LegDashCommand{power, direction});
}

CommandResult Simulator::dash_legs(world::Player& player, std::optional<LegDashCommand> left,
                                   std::optional<LegDashCommand> right) {
  open_cycle();
  if (!body_slot_free(player) || (!left && !right)) {
    return CommandResult::ignored();
  }
  const auto store = [this](world::LegDash& leg, const LegDashCommand& command) {
    leg.pending = true;
    leg.power = model::clamp_dash_power(world_.params, command.power);
    leg.direction = model::clamp_dash_direction(world_.params, command.direction);
  };
  if (left) store(player.legs[0], *left);
  if (right) store(player.legs[1], *right);
  player.body_command_done = true;
  player.dashed_this_cycle = true;
  return CommandResult::executed();
}

CommandResult Simulator::turn(world::Player& player, double moment) {
  open_cycle();
  if (!body_slot_free(player)) {
    return CommandResult::ignored();
  }
  const rcss::params::PlayerType& type = world_.type_of(player);
  const double noise = 1.0 + uniform(world_.rng, -world_.params.player_rand,
                                     world_.params.player_rand);
  player.pending_body = model::normalize_angle(
      player.body + noise * model::turn_angle(world_.params, type, moment, player.vel.norm()));
  player.body_command_done = true;
  ++player.counts.turn;
  return CommandResult::executed();
}

CommandResult Simulator::turn_neck(world::Player& player, double moment) {
  open_cycle();
  if (!player.connected || player.sent_off || player.turn_neck_done) {
    return CommandResult::ignored();
  }
  const rcss::params::ServerParams& p = world_.params;
  const double delta = std::clamp(moment, p.minneckmoment, p.maxneckmoment) * kDegToRad;
  player.neck = std::clamp(player.neck + delta, p.minneckang * kDegToRad, p.maxneckang * kDegToRad);
  player.turn_neck_done = true;
  ++player.counts.turn_neck;
  return CommandResult::executed();
}

CommandResult Simulator::kick(world::Player& player, double power, double direction) {
  open_cycle();
  if (!body_slot_free(player)) {
    return CommandResult::ignored();
  }
  const rcss::params::ServerParams& p = world_.params;
  player.body_command_done = true;
  player.kicked_last_cycle = true;
  player.state |= world::state_bits::kKick;
  power = std::clamp(power, p.minpower, p.maxpower);
  const double dir = std::clamp(direction, p.minmoment, p.maxmoment) * kDegToRad;

  if (rcss::ignores_kicks(world_.play_mode)) {
    player.state |= world::state_bits::kKickFault;
    return CommandResult::executed();
  }
  if (!kickable(world_, player)) {
    player.state |= world::state_bits::kKickFault;
    referee_.failed_kick_taken(player);
    return CommandResult::executed();
  }
  const rcss::params::PlayerType& type = world_.type_of(player);
  const Eigen::Vector2d rel = world_.ball.pos - player.pos;
  const double dir_diff =
      std::fabs(model::normalize_angle(std::atan2(rel.y(), rel.x()) - player.body));
  const double dist_ball = rel.norm() - type.player_size - p.ball_size;
  const double eff = model::kick_effective_power(type, power, dir_diff, dist_ball);
  Eigen::Vector2d accel = model::polar(eff, player.body + dir);
  const double max_rand =
      model::kick_noise_radius(p, type, power, dir_diff, dist_ball, world_.ball.vel.norm());
  const double noise_r = uniform(world_.rng, 0.0, max_rand);
  accel += model::polar(noise_r, uniform(world_.rng, -kPi, kPi));

  world_.ball_holder.reset();
  world_.ball.accel += accel;
  referee_.kick_taken(player);
  ++player.counts.kick;
  return CommandResult::executed();
}

CommandResult Simulator::tackle(world::Player& player, double direction, bool foul) {
  open_cycle();
  if (!body_slot_free(player)) {
    return CommandResult::ignored();
  }
  const rcss::params::ServerParams& p = world_.params;
  player.body_command_done = true;
  player.tackle_cycles = p.tackle_cycles;
  player.tackle_this_cycle = true;
  ++player.counts.tackle;

  const Eigen::Vector2d ball_rel = relative_to(player, world_.ball.pos, player.body);
  const double reach = ball_rel.x() > 0.0 ? p.tackle_dist : p.tackle_back_dist;
  if (std::fabs(reach) <= 1.0e-5) {
    player.state |= world::state_bits::kTackleFault;
    return CommandResult::executed();
  }
  double exponent = p.tackle_exponent;
  if (foul) {
    foul = std::any_of(world_.players.begin(), world_.players.end(),
                       [&](const world::Player& other) {
                         return other.connected && !other.sent_off && other.side != player.side &&
                                kickable(world_, other);
                       });
    if (foul) {
      exponent = p.foul_exponent;
    }
  }
  const double fail = model::tackle_failure_probability(p, ball_rel, exponent);
  if (fail >= 1.0) {
    referee_.failed_tackle_taken(player, foul);
    player.state |= world::state_bits::kTackleFault;
    return CommandResult::executed();
  }
  if (!chance(world_.rng, 1.0 - fail)) {
    referee_.failed_tackle_taken(player, foul);
    player.state |= world::state_bits::kTackle | world::state_bits::kTackleFault;
    return CommandResult::executed();
  }
  player.state |= world::state_bits::kTackle;
  if (ignores_tackles(world_.play_mode)) {
    return CommandResult::executed();
  }
  if (foul) {
    player.tackle_cycles = 0;
  }
  const double angle = std::clamp(direction, p.minmoment, p.maxmoment) * kDegToRad;
  const double ball_angle = std::atan2(ball_rel.y(), ball_rel.x());
  Eigen::Vector2d accel =
      model::polar(model::tackle_effective_power(p, angle, ball_angle), angle + player.body);
  const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
  const double speed_rate =
      0.5 + 0.5 * (world_.ball.vel.norm() / (p.ball_speed_max * p.ball_decay));
  const double max_rand =
      world_.type_of(player).kick_rand * p.tackle_rand_factor * (pos_rate + speed_rate);
  const double noise_r = uniform(world_.rng, 0.0, max_rand);
  accel += model::polar(noise_r, uniform(world_.rng, -kPi, kPi));

  world_.ball_holder.reset();
  world_.ball.accel += accel;
  referee_.tackle_taken(player, foul);
  return CommandResult::executed();
}

CommandResult Simulator::catch_ball(world::Player& player, double direction) {
  open_cycle();
  if (!body_slot_free(player)) {
    return CommandResult::ignored();
  }
  const rcss::params::ServerParams& p = world_.params;
  player.body_command_done = true;
  player.state |= world::state_bits::kCatch;
  const bool penalty_mode = world_.play_mode >= rcss::PlayMode::PenaltySetupL &&
                            world_.play_mode <= rcss::PlayMode::PenaltyScoreR;
  if (!player.goalie || player.catch_ban_cycles > 0 ||
      (world_.play_mode != rcss::PlayMode::PlayOn && !penalty_mode)) {
    player.state |= world::state_bits::kCatchFault;
    return CommandResult::executed();
  }
  player.catch_ban_cycles = p.catch_ban_cycle;
  const rcss::params::PlayerType& type = world_.type_of(player);
  const double catch_angle =
      player.body + std::clamp(direction, p.min_catch_angle, p.max_catch_angle) * kDegToRad;
  const Eigen::Vector2d rel = relative_to(player, world_.ball.pos, catch_angle);
  if (!model::in_catchable_area(p, type, rel)) {
    player.state |= world::state_bits::kCatchFault;
    return CommandResult::executed();
  }
  ++player.counts.catch_;
  player.goalie_moves = 0;
  if (chance(world_.rng, model::catch_probability(p, type, rel))) {
    Eigen::Vector2d to_ball = world_.ball.pos - player.pos;
    const double distance = to_ball.norm();
    if (distance > 0.0) {
      to_ball *= (distance - p.ball_size - type.player_size) / distance;
    }
    player.pos += to_ball;
    player.body = std::atan2(to_ball.y(), to_ball.x());
    player.pending_body = player.body;
    player.vel.setZero();
    referee_.announce(std::string("goalie_catch_ball_") + rcss::side_char(player.side));
    resolve_collisions();
    referee_.ball_touched(player);
    referee_.ball_caught(player);
    if (world_.play_mode == rcss::PlayMode::FreeKickL ||
        world_.play_mode == rcss::PlayMode::FreeKickR) {
      world_.ball_holder = world::World::index_of(player.side, player.unum);
    }
    return CommandResult::executed();
  }
  player.state |= world::state_bits::kCatchFault;
  // Punch: the ball's velocity component along the catch direction reverses.
  const double c = std::cos(catch_angle);
  const double s = std::sin(catch_angle);
  const Eigen::Vector2d v = world_.ball.vel;
  const double along = v.x() * c + v.y() * s;
  const Eigen::Vector2d punched = v - 2.0 * along * Eigen::Vector2d(c, s);
  world_.ball.accel += punched - v;
  referee_.ball_touched(player);
  referee_.ball_punched(player);
  return CommandResult::executed();
}

CommandResult Simulator::move(world::Player& player, double x, double y) {
  open_cycle();
  if (!body_slot_free(player)) {
    return CommandResult::ignored();
  }
  const rcss::PlayMode mode = world_.play_mode;
  const double s = rcss::sign(player.side);
  CommandResult result = CommandResult::executed();
  if (mode == rcss::PlayMode::BeforeKickOff || mode == rcss::PlayMode::GoalL ||
      mode == rcss::PlayMode::GoalR) {
    if (mode == rcss::PlayMode::BeforeKickOff && world_.params.forbid_kick_off_offside &&
        x >= -world_.type_of(player).player_size) {
      result = CommandResult::warned("moving_to_opponent_field");
    }
    player.pos = {x * s, y * s};
    resolve_collisions();
  } else if ((mode == rcss::PlayMode::FreeKickL || mode == rcss::PlayMode::FreeKickR) &&
             world_.ball_holder == world::World::index_of(player.side, player.unum)) {
    if (world_.params.goalie_max_moves >= 0 && player.goalie_moves >= world_.params.goalie_max_moves) {
      return CommandResult::failed("too_many_moves");
    }
    player.pos = {x * s, y * s};
    ++player.goalie_moves;
  } else {
    return CommandResult::ignored();
  }
  player.legs = {};
  player.body_command_done = true;
  ++player.counts.move;
  return result;
}

CommandResult Simulator::change_view(world::Player& player, world::ViewWidth width,
                                     world::ViewQuality quality) {
  open_cycle();
  if (!player.connected || (player.synch_see && quality == world::ViewQuality::Low)) {
    return CommandResult::ignored();
  }
  player.view_width = width;
  player.view_quality = quality;
  ++player.counts.change_view;
  return CommandResult::executed();
}

CommandResult Simulator::pointto(world::Player& player, double dist, double direction) {
  open_cycle();
  if (!player.connected || player.arm_movable_cycles > 0) {
    return CommandResult::ignored();
  }
  player.arm_target = player.pos + model::polar(dist, player.head() + direction * kDegToRad);
  player.arm_movable_cycles = world_.params.point_to_ban;
  player.arm_expires_cycles = world_.params.point_to_duration;
  ++player.counts.pointto;
  return CommandResult::executed();
}

CommandResult Simulator::pointto_off(world::Player& player) {
  open_cycle();
  if (!player.connected || player.arm_movable_cycles > 0) {
    return CommandResult::ignored();
  }
  player.arm_target.reset();
  player.arm_expires_cycles = 0;
  ++player.counts.pointto;
  return CommandResult::executed();
}

CommandResult Simulator::attentionto(world::Player& player, rcss::Side side, int unum) {
  open_cycle();
  if (!player.connected || unum < 1 || unum > 11 ||
      (side == player.side && unum == player.unum) || !world_.player(side, unum).connected) {
    return CommandResult::ignored();
  }
  player.attention_side = side;
  player.attention_unum = unum;
  ++player.counts.attentionto;
  return CommandResult::executed();
}

CommandResult Simulator::attentionto_off(world::Player& player) {
  open_cycle();
  if (!player.connected) {
    return CommandResult::ignored();
  }
  player.attention_side.reset();
  player.attention_unum = 0;
  ++player.counts.attentionto;
  return CommandResult::executed();
}

CommandResult Simulator::change_focus(world::Player& player, double dist_moment,
                                      double dir_moment) {
  open_cycle();
  if (!player.connected) {
    return CommandResult::ignored();
  }
  const double half_angle = visible_angle(world_, player) * 0.5;
  player.focus_dist = std::clamp(player.focus_dist + dist_moment, 0.0, 40.0);
  player.focus_dir = std::clamp(
      model::normalize_angle(player.focus_dir + dir_moment * kDegToRad), -half_angle, half_angle);
  ++player.counts.change_focus;
  return CommandResult::executed();
}

CommandResult Simulator::say(world::Player& player) {
  open_cycle();
  if (!player.connected) {
    return CommandResult::ignored();
  }
  ++player.counts.say;
  ++world_.team(player.side).say_count;
  return CommandResult::executed();
}

}  // namespace hamr::sim::physics
