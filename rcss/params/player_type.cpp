#include "rcss/params/player_type.hpp"

namespace hamr::rcss::params {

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
  return type;
}

}  // namespace hamr::rcss::params
