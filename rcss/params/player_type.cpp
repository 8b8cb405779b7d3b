#include "rcss/params/player_type.hpp"

#include <array>

#include <fmt/format.h>

#include "rcss/format/number.hpp"

namespace hamr::rcss::params {
namespace {

// One field of the player_type message: its name, where it lives and the
// client version that first receives it. The table order is the wire order.
struct Field {
  std::string_view name;
  double PlayerType::*member;
  int since;
};

constexpr std::array<Field, 29> kFields = {{
    {"player_speed_max", &PlayerType::player_speed_max, 7},
    {"stamina_inc_max", &PlayerType::stamina_inc_max, 7},
    {"player_decay", &PlayerType::player_decay, 7},
    {"inertia_moment", &PlayerType::inertia_moment, 7},
    {"dash_power_rate", &PlayerType::dash_power_rate, 7},
    {"player_size", &PlayerType::player_size, 7},
    {"kickable_margin", &PlayerType::kickable_margin, 7},
    {"kick_rand", &PlayerType::kick_rand, 7},
    {"extra_stamina", &PlayerType::extra_stamina, 7},
    {"effort_max", &PlayerType::effort_max, 7},
    {"effort_min", &PlayerType::effort_min, 7},
    {"kick_power_rate", &PlayerType::kick_power_rate, 14},
    {"foul_detect_probability", &PlayerType::foul_detect_probability, 14},
    {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch, 14},
    {"unum_far_length", &PlayerType::unum_far_length, 18},
    {"unum_too_far_length", &PlayerType::unum_too_far_length, 18},
    {"team_far_length", &PlayerType::team_far_length, 18},
    {"team_too_far_length", &PlayerType::team_too_far_length, 18},
    {"player_max_observation_length", &PlayerType::player_max_observation_length, 18},
    {"ball_vel_far_length", &PlayerType::ball_vel_far_length, 18},
    {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length, 18},
    {"ball_max_observation_length", &PlayerType::ball_max_observation_length, 18},
    {"flag_chg_far_length", &PlayerType::flag_chg_far_length, 18},
    {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length, 18},
    {"flag_max_observation_length", &PlayerType::flag_max_observation_length, 18},
    {"dist_noise_rate", &PlayerType::dist_noise_rate, 19},
    {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate, 19},
    {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate, 19},
    {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate, 19},
}};

}  // namespace

PlayerType PlayerType::from_defaults(const ServerParams& server) {
  PlayerType type;
  type.id = 0;
  type.player_speed_max = server.player_speed_max;
  type.stamina_inc_max = server.stamina_inc_max;
  type.player_decay = server.player_decay;
  type.inertia_moment = server.inertia_moment;
  type.dash_power_rate = server.dash_power_rate;
  type.player_size = server.player_size;
  type.kickable_margin = server.kickable_margin;
  type.kick_rand = server.kick_rand;
  type.extra_stamina = server.extra_stamina;
  type.effort_max = server.effort_init;
  type.effort_min = server.effort_min;
  type.kick_power_rate = server.kick_power_rate;
  type.foul_detect_probability = server.foul_detect_probability;
  type.catchable_area_l_stretch = 1.0;
  type.dist_noise_rate = server.dist_noise_rate;
  type.focus_dist_noise_rate = server.focus_dist_noise_rate;
  type.land_dist_noise_rate = server.land_dist_noise_rate;
  type.land_focus_dist_noise_rate = server.land_focus_dist_noise_rate;
  return type;
}

std::string PlayerType::to_message(int version) const {
  std::string out;
  out.reserve(1024);
  out += "(player_type (id ";
  format::append_integer(out, id);
  out += ')';
  for (const Field& field : kFields) {
    if (field.since > version) {
      break;
    }
    out += '(';
    out += field.name;
    out += ' ';
    format::append_number(out, this->*field.member);
    out += ')';
  }
  out += ')';
  return out;
}

tl::expected<PlayerType, std::string> PlayerType::from_message(const sexpr::Value& message) {
  if (message.head() != "player_type") {
    return tl::unexpected(std::string("not a player_type message"));
  }
  PlayerType type;
  bool has_id = false;
  for (std::size_t i = 1; i < message.size(); ++i) {
    const sexpr::Value& pair = message[i];
    if (!pair.is_list() || pair.size() != 2 || !pair[0].is_symbol() || !pair[1].is_symbol()) {
      return tl::unexpected(fmt::format("malformed player_type entry {}", i));
    }
    const std::string& name = pair[0].text();
    if (name == "id") {
      const auto id = pair[1].as_int();
      if (!id || *id < 0 || *id > 1000) {
        return tl::unexpected(fmt::format("bad player_type id '{}'", pair[1].text()));
      }
      type.id = static_cast<int>(*id);
      has_id = true;
      continue;
    }
    for (const Field& field : kFields) {
      if (field.name != name) {
        continue;
      }
      const auto value = pair[1].as_double();
      if (!value) {
        return tl::unexpected(fmt::format("bad value '{}' for {}", pair[1].text(), name));
      }
      type.*field.member = *value;
      break;
    }
  }
  if (!has_id) {
    return tl::unexpected(std::string("player_type without id"));
  }
  return type;
}

}  // namespace hamr::rcss::params
