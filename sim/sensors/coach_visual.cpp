#include "sim/sensors/coach_visual.hpp"

#include "rcss/geometry/angles.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::normalize_rad;

// The global direction the player points at (rcssserver coach calcPointDir).
int point_direction(const world::Player& p) {
  return rounded_degrees(normalize_rad(angle_of(*p.arm_target - p.pos)));
}

void append_goals_and_ball(std::string& out, const world::World& world, bool long_names) {
  out += long_names ? " ((goal r) 52.5 0) ((goal l) -52.5 0) ((ball) " : " ((g r) 52.5 0) ((g l) -52.5 0) ((b) ";
  append_number(out, world.ball.pos.x());
  append_sp(out, world.ball.pos.y());
  append_sp(out, world.ball.vel.x());
  append_sp(out, world.ball.vel.y());
  out.push_back(')');
}

// Flags after body/neck[/point]: tackling, kicked, foul-charged, card, as
// far as `version` has them. `with_point` drops the foul flag (rcssserver
// v14 prints `f` only for players not pointing).
void append_flags(std::string& out, const world::Player& p, int version, bool with_point) {
  if (version < 8) {
    return;
  }
  if (p.tackle_cycles > 0) {
    out += " t";
  } else if (version >= 13 && p.kicked_last_cycle) {
    out += " k";
  } else if (version >= 14 && !with_point && p.foul_charged_cycles > 0) {
    out += " f";
  }
  if (version >= 14) {
    if (p.card == world::Card::Red) {
      out += " r";
    } else if (p.card == world::Card::Yellow) {
      out += " y";
    }
  }
}

// One player in see_global (`look` = false) or ok look (`look` = true).
void append_player(std::string& out, const world::World& world, const world::Player& p,
                   int version, CoachViewer viewer, bool look) {
  out += " (";
  append_player_name(out, world, p, viewer, version < 7);
  if (version < 7) {
    // v1 order: position, body, neck, velocity; degrees truncated.
    append_sp(out, p.pos.x());
    append_sp(out, p.pos.y());
    append_sp_int(out, truncated_degrees(p.body));
    append_sp_int(out, truncated_degrees(p.neck));
    append_sp(out, p.vel.x());
    append_sp(out, p.vel.y());
    out.push_back(')');
    return;
  }
  append_sp(out, p.pos.x());
  append_sp(out, p.pos.y());
  append_sp(out, p.vel.x());
  append_sp(out, p.vel.y());
  append_sp_int(out, rounded_degrees(p.body));
  append_sp_int(out, rounded_degrees(p.neck));
  // `look` answers one protocol step behind see_global: v8–12 look has no
  // point or flags, v13+ look has the v8 point and tackle flag.
  const int format = look ? (version >= 13 ? 8 : 7) : version;
  const bool with_point = format >= 8 && p.arm_target.has_value();
  if (with_point) {
    append_sp_int(out, point_direction(p));
  }
  append_flags(out, p, format, with_point);
  out.push_back(')');
}

void append_objects(std::string& out, const world::World& world, int version, CoachViewer viewer,
                    bool look) {
  append_goals_and_ball(out, world, version < 7);
  for (const world::Player& p : world.players) {
    if (p.connected) {
      append_player(out, world, p, version, viewer, look);
    }
  }
  out.push_back(')');
}

}  // namespace

void render_see_global(std::string& out, const world::World& world, int version,
                       CoachViewer viewer) {
  out += version >= 7 ? "(see_global " : "(see ";
  append_int(out, world.time);
  append_objects(out, world, version, viewer, false);
}

void render_look(std::string& out, const world::World& world, int version, CoachViewer viewer) {
  out += "(ok look ";
  append_int(out, world.time);
  append_objects(out, world, version, viewer, true);
}

}  // namespace hamr::sim::sensors
