#include "sim/log/show.hpp"

#include <fmt/format.h>

#include "rcss/geometry/angles.hpp"
#include "sim/sensors/see_schedule.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::log {

namespace {

using rcss::geometry::rad_to_deg;
using sensors::append_int;
using sensors::append_number;
using sensors::append_sp;
using sensors::append_sp_int;
using sensors::quantize;

// Monitor precision of positions/velocities and of angles.
constexpr double kPrec = 0.0001;
constexpr double kDegPrec = 0.001;

void append_team_names_scores(std::string& out, const world::World& world) {
  for (const world::Team& team : world.teams) {
    out.push_back(' ');
    out += team.name.empty() ? std::string_view("null") : std::string_view(team.name);
  }
  for (const world::Team& team : world.teams) {
    append_sp_int(out, team.score);
  }
  const world::Team& l = world.teams[0];
  const world::Team& r = world.teams[1];
  if (l.penalty_scored + l.penalty_missed > 0 || r.penalty_scored + r.penalty_missed > 0) {
    append_sp_int(out, l.penalty_scored);
    append_sp_int(out, l.penalty_missed);
    append_sp_int(out, r.penalty_scored);
    append_sp_int(out, r.penalty_missed);
  }
}

void append_player(std::string& out, const world::World& world, const world::Player& p,
                   int version) {
  out += " ((";
  out.push_back(rcss::side_char(p.side));
  append_sp_int(out, p.unum);
  out.push_back(')');
  append_sp_int(out, p.type);
  unsigned state = 0;
  if (p.connected) {
    state = p.state | world::state_bits::kEnabled | (p.goalie ? world::state_bits::kGoalie : 0U);
  }
  if (state == 0) {
    out += " 0";
  } else {
    fmt::format_to(std::back_inserter(out), " {:#x}", state);
  }
  append_sp(out, quantize(p.pos.x(), kPrec));
  append_sp(out, quantize(p.pos.y(), kPrec));
  append_sp(out, quantize(p.vel.x(), kPrec));
  append_sp(out, quantize(p.vel.y(), kPrec));
  append_sp(out, quantize(rad_to_deg(p.body), kDegPrec));
  append_sp(out, quantize(rad_to_deg(p.neck), kDegPrec));
  if (p.arm_target) {
    append_sp(out, quantize(p.arm_target->x(), kPrec));
    append_sp(out, quantize(p.arm_target->y(), kPrec));
  }
  out += " (v ";
  out += p.view_quality == world::ViewQuality::High ? "h " : "l ";
  append_number(out, quantize(rad_to_deg(sensors::visible_angle(world.params, p)), kDegPrec));
  out.push_back(')');
  if (version >= 5) {
    out += " (fp ";
    append_number(out, quantize(p.focus_dist, kPrec));
    append_sp(out, quantize(rad_to_deg(p.focus_dir), kPrec));
    out.push_back(')');
  }
  out += " (s ";
  append_number(out, p.stamina);
  append_sp(out, p.effort);
  append_sp(out, p.recovery);
  if (version >= 4) {
    append_sp(out, p.capacity);
  }
  out.push_back(')');
  if (p.connected && p.attention_side) {
    out += " (f ";
    out.push_back(rcss::side_char(*p.attention_side));
    append_sp_int(out, p.attention_unum);
    out.push_back(')');
  }
  const world::CommandCounts& c = p.counts;
  out += " (c ";
  append_int(out, c.kick);
  append_sp_int(out, c.dash);
  append_sp_int(out, c.turn);
  append_sp_int(out, c.catch_);
  append_sp_int(out, c.move);
  append_sp_int(out, c.turn_neck);
  append_sp_int(out, c.change_view);
  append_sp_int(out, c.say);
  append_sp_int(out, c.tackle);
  append_sp_int(out, c.pointto);
  append_sp_int(out, c.attentionto);
  if (version >= 5) {
    append_sp_int(out, c.change_focus);
  }
  out += "))";
}

void append_ball_and_players(std::string& out, const world::World& world, int version) {
  out += " ((b)";
  append_sp(out, quantize(world.ball.pos.x(), kPrec));
  append_sp(out, quantize(world.ball.pos.y(), kPrec));
  append_sp(out, quantize(world.ball.vel.x(), kPrec));
  append_sp(out, quantize(world.ball.vel.y(), kPrec));
  out.push_back(')');
  for (const world::Player& p : world.players) {
    append_player(out, world, p, version);
  }
  out.push_back(')');
}

}  // namespace

void render_show(std::string& out, const world::World& world, int version) {
  out += "(show ";
  append_int(out, world.time);
  out += " (pm ";
  append_int(out, static_cast<int>(world.play_mode));
  out += ") (tm";
  append_team_names_scores(out, world);
  out.push_back(')');
  append_ball_and_players(out, world, version);
}

void render_show_body(std::string& out, const world::World& world, int version) {
  out += "(show ";
  append_int(out, world.time);
  append_ball_and_players(out, world, version);
}

void render_msg(std::string& out, int time, int board, std::string_view text) {
  out += "(msg ";
  append_int(out, time);
  append_sp_int(out, board);
  out += " \"";
  out += text;
  out += "\")";
}

void render_playmode(std::string& out, const world::World& world) {
  out += "(playmode ";
  append_int(out, world.time);
  out.push_back(' ');
  out += rcss::to_string(world.play_mode);
  out.push_back(')');
}

void render_team(std::string& out, const world::World& world) {
  out += "(team ";
  append_int(out, world.time);
  append_team_names_scores(out, world);
  out.push_back(')');
}

}  // namespace hamr::sim::log
