#pragma once

#include <string>

#include "rcss/params/server_params.hpp"

namespace hamr::rcss::params {

// One heterogeneous player type (rcssserver `HeteroPlayer`): the physical
// constants that differ between types. Type 0 always holds the server's
// defaults (`from_defaults`); types 1…player_types−1 are drawn from a seed
// (see hetero_generator.hpp). A plain value, freely copied.
struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;

  // The default type (id 0) for `server`.
  static PlayerType from_defaults(const ServerParams& server);

  // Kickable distance between player and ball centres.
  double kickable_area(const ServerParams& server) const {
    return player_size + server.ball_size + kickable_margin;
  }
  // Speed reached by dashing at full power forever.
  double reachable_speed(const ServerParams& server) const {
    return server.max_dash_power * dash_power_rate * effort_max / (1.0 - player_decay);
  }
};

}  // namespace hamr::rcss::params
