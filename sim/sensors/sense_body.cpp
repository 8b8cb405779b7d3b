#include "sim/sensors/sense_body.hpp"

#include <cmath>

#include "rcss/geometry/angles.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

namespace {

void append_count(std::string& out, std::string_view name, int count) {
  out += " (";
  out += name;
  append_sp_int(out, count);
  out.push_back(')');
}

}  // namespace

void render_sense_body(std::string& out, const world::World& world, const world::Player& player) {
  using rcss::geometry::angle_of;
  using rcss::geometry::normalize_rad;
  const int version = player.version;

  out += "(sense_body ";
  append_int(out, world.time);

  out += " (view_mode ";
  out += view_quality_name(player.view_quality);
  out.push_back(' ');
  out += view_width_name(player.view_width);
  out.push_back(')');

  out += " (stamina ";
  append_number(out, player.stamina);
  append_sp(out, player.effort);
  if (version >= 13) {
    append_sp(out, player.capacity);
  }
  out.push_back(')');

  out += " (speed ";
  append_number(out, quantize(player.vel.norm(), 0.01));
  if (version >= 6) {
    append_sp_int(out, truncated_degrees(normalize_rad(angle_of(player.vel) - player.head())));
  }
  out.push_back(')');

  if (version >= 5) {
    append_count(out, "head_angle", truncated_degrees(player.neck));
  }

  const world::CommandCounts& counts = player.counts;
  append_count(out, "kick", counts.kick);
  append_count(out, "dash", counts.dash);
  append_count(out, "turn", counts.turn);
  append_count(out, "say", counts.say);
  if (version >= 5) {
    append_count(out, "turn_neck", counts.turn_neck);
  }
  if (version >= 7) {
    append_count(out, "catch", counts.catch_);
    append_count(out, "move", counts.move);
    append_count(out, "change_view", counts.change_view);
  }
  if (version >= 18) {
    append_count(out, "change_focus", counts.change_focus);
  }

  if (version >= 8) {
    // The pointing target relative to the head, rounded to 0.1 m / 0.1°,
    // the direction then truncated to whole degrees (rcssserver Arm::State).
    double target_dist = 0.0;
    double target_dir = 0.0;
    if (player.arm_target) {
      const Eigen::Vector2d rel = *player.arm_target - player.pos;
      const double dir = normalize_rad(angle_of(rel) - player.head());
      target_dist = std::nearbyint(rel.norm() * 10.0) * 0.1;
      target_dir = std::nearbyint(rcss::geometry::rad_to_deg(dir) * 10.0) * 0.1;
    }
    out += " (arm (movable ";
    append_int(out, player.arm_movable_cycles);
    out += ") (expires ";
    append_int(out, player.arm_expires_cycles);
    out += ") (target ";
    append_number(out, target_dist);
    append_sp_int(out, static_cast<int>(target_dir));
    out += ") (count ";
    append_int(out, counts.pointto);
    out += "))";

    out += " (focus (target ";
    if (player.attention_side) {
      out.push_back(rcss::side_char(*player.attention_side));
      append_sp_int(out, player.attention_unum);
    } else {
      out += "none";
    }
    out += ") (count ";
    append_int(out, counts.attentionto);
    out += "))";

    out += " (tackle (expires ";
    append_int(out, player.tackle_cycles);
    out += ") (count ";
    append_int(out, counts.tackle);
    out += "))";
  }

  if (version >= 12) {
    out += " (collision";
    if (player.collided_ball) {
      out += " (ball)";
    }
    if (player.collided_player) {
      out += " (player)";
    }
    if (player.collided_post) {
      out += " (post)";
    }
    if (!player.collided_ball && !player.collided_player && !player.collided_post) {
      out += " none";
    }
    out.push_back(')');
  }

  if (version >= 14) {
    out += " (foul (charged ";
    append_int(out, player.foul_charged_cycles);
    out += ") (card ";
    out += player.card == world::Card::Red      ? "red"
           : player.card == world::Card::Yellow ? "yellow"
                                                : "none";
    out += "))";
  }

  if (version >= 18) {
    out += " (focus_point ";
    append_number(out, player.focus_dist);
    append_sp(out, rcss::geometry::rad_to_deg(player.focus_dir));
    out.push_back(')');
  }

  out.push_back(')');
}

}  // namespace hamr::sim::sensors
