#include "sim/sensors/fullstate.hpp"

#include "rcss/geometry/angles.hpp"
#include "rcss/play_mode.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::rad_to_deg;

// The pointing target relative to the player's head, zero when not pointing.
Eigen::Vector2d arm_relative(const world::Player& p) {
  if (!p.arm_target) {
    return Eigen::Vector2d::Zero();
  }
  const Eigen::Vector2d rel = *p.arm_target - p.pos;
  const double angle = -p.head();
  return {rel.x() * std::cos(angle) - rel.y() * std::sin(angle),
          rel.x() * std::sin(angle) + rel.y() * std::cos(angle)};
}

// The pmode word: the play mode, or goalie_catch_ball_l|r during the free
// kick after a catch.
std::string_view pmode_name(const world::World& world) {
  if (world.ball_holder) {
    if (world.play_mode == rcss::PlayMode::FreeKickL) {
      return "goalie_catch_ball_l";
    }
    if (world.play_mode == rcss::PlayMode::FreeKickR) {
      return "goalie_catch_ball_r";
    }
  }
  return rcss::to_string(world.play_mode);
}

void append_player(std::string& out, const world::Player& p, int version) {
  out += " ((p ";
  out.push_back(rcss::side_char(p.side));
  append_sp_int(out, p.unum);
  if (p.goalie) {
    out += " g";
  }
  if (version >= 14 || !p.goalie) {
    append_sp_int(out, p.type);
  }
  out += ") ";
  append_number(out, p.pos.x());
  append_sp(out, p.pos.y());
  append_sp(out, p.vel.x());
  append_sp(out, p.vel.y());
  append_sp(out, rad_to_deg(p.body));
  append_sp(out, rad_to_deg(p.neck));
  if (p.arm_target) {
    const Eigen::Vector2d arm = arm_relative(p);
    append_sp(out, arm.norm());
    append_sp(out, angle_of(arm));
  }
  if (version >= 18) {
    out += " (focus_point ";
    append_number(out, p.focus_dist);
    append_sp(out, rad_to_deg(p.focus_dir));
    out.push_back(')');
  }
  out += " (stamina ";
  append_number(out, p.stamina);
  append_sp(out, p.effort);
  append_sp(out, p.recovery);
  if (version >= 13) {
    append_sp(out, p.capacity);
  }
  out.push_back(')');
  if (version >= 13) {
    if (p.tackle_cycles > 0) {
      out += " t";
    } else if (p.kicked_last_cycle) {
      out += " k";
    } else if (version >= 14 && p.foul_charged_cycles > 0) {
      out += " f";
    }
  }
  if (version >= 14) {
    if (p.card == world::Card::Red) {
      out += " r";
    } else if (p.card == world::Card::Yellow) {
      out += " y";
    }
  }
  out.push_back(')');
}

// The v5–v7 form (rcssserver FullStateSenderPlayerV5): values quantised to
// 0.001, stamina as an integer, no counts or arm, players as `(l_1 …)`.
void render_v5(std::string& out, const world::World& world, const world::Player& player) {
  constexpr double kStep = 0.001;
  out += "(fullstate ";
  append_int(out, world.time);
  out += " (pmode ";
  out += pmode_name(world);
  out += ") (vmode ";
  out += view_quality_name(player.view_quality);
  out.push_back(' ');
  out += view_width_name(player.view_width);
  out.push_back(')');
  // rcssserver's v5 sender reports the right team's score as the left
  // one and 0 for the right; kept for byte compatibility.
  out += " (score ";
  append_int(out, world.teams[0].name.empty() ? 0 : world.teams[1].score);
  out += " 0)";
  out += " (ball ";
  append_number(out, quantize(world.ball.pos.x(), kStep));
  append_sp(out, quantize(world.ball.pos.y(), kStep));
  append_sp(out, quantize(world.ball.vel.x(), kStep));
  append_sp(out, quantize(world.ball.vel.y(), kStep));
  out.push_back(')');
  for (const world::Player& p : world.players) {
    if (!p.connected) {
      continue;
    }
    out += " (";
    out.push_back(rcss::side_char(p.side));
    out.push_back('_');
    append_int(out, p.unum);
    append_sp(out, quantize(p.pos.x(), kStep));
    append_sp(out, quantize(p.pos.y(), kStep));
    append_sp(out, quantize(p.vel.x(), kStep));
    append_sp(out, quantize(p.vel.y(), kStep));
    append_sp(out, quantize(rad_to_deg(p.body), kStep));
    append_sp(out, quantize(rad_to_deg(p.neck), kStep));
    append_sp_int(out, static_cast<int>(p.stamina));
    append_sp(out, quantize(p.effort, 0.0001));
    append_sp(out, quantize(p.recovery, 0.0001));
    out.push_back(')');
  }
  out.push_back(')');
}

}  // namespace

void render_fullstate(std::string& out, const world::World& world, const world::Player& player) {
  const int version = player.version;
  if (version < 5) {
    return;
  }
  if (version < 8) {
    render_v5(out, world, player);
    return;
  }
  out += "(fullstate ";
  append_int(out, world.time);
  out += " (pmode ";
  out += pmode_name(world);
  out += ") (vmode ";
  out += view_quality_name(player.view_quality);
  out.push_back(' ');
  out += view_width_name(player.view_width);
  out.push_back(')');

  const world::CommandCounts& c = player.counts;
  out += " (count ";
  append_int(out, c.kick);
  append_sp_int(out, c.dash);
  append_sp_int(out, c.turn);
  append_sp_int(out, c.catch_);
  append_sp_int(out, c.move);
  append_sp_int(out, c.turn_neck);
  append_sp_int(out, c.change_view);
  append_sp_int(out, c.say);
  if (version >= 18) {
    append_sp_int(out, c.change_focus);
  }
  out.push_back(')');

  const Eigen::Vector2d arm = arm_relative(player);
  out += " (arm (movable ";
  append_int(out, player.arm_movable_cycles);
  out += ") (expires ";
  append_int(out, player.arm_expires_cycles);
  out += ") (target ";
  append_number(out, arm.norm());
  append_sp_int(out, rounded_degrees(angle_of(arm)));
  out += ") (count ";
  append_int(out, c.pointto);
  out += "))";

  const rcss::Side own = player.side;
  out += " (score ";
  append_int(out, world.team(own).score);
  append_sp_int(out, world.team(rcss::opposite(own)).score);
  out.push_back(')');

  out += " ((b) ";
  append_number(out, world.ball.pos.x());
  append_sp(out, world.ball.pos.y());
  append_sp(out, world.ball.vel.x());
  append_sp(out, world.ball.vel.y());
  out.push_back(')');

  for (const world::Player& p : world.players) {
    if (p.connected) {
      append_player(out, p, version);
    }
  }
  out.push_back(')');
}

}  // namespace hamr::sim::sensors
