#pragma once

// The table of every rcssserver player parameter (v19, `player::` options):
// C++ type, name, built-in default and the lowest client protocol version
// that receives it in `(player_param …)`. Sorted by name, which is also the
// order they are sent in. Expand it with an X(type, name, default, since)
// macro.
//
// clang-format off
#define HAMR_PLAYER_PARAMS(X) \
  X(bool, allow_mult_default_type, false, 12) \
  X(double, catchable_area_l_stretch_max, 1.3, 14) \
  X(double, catchable_area_l_stretch_min, 1.0, 14) \
  X(double, dash_power_rate_delta_max, 0.0, 7) \
  X(double, dash_power_rate_delta_min, 0.0, 7) \
  X(double, effort_max_delta_factor, -0.004, 7) \
  X(double, effort_min_delta_factor, -0.004, 7) \
  X(double, extra_stamina_delta_max, 50.0, 7) \
  X(double, extra_stamina_delta_min, 0.0, 7) \
  X(double, foul_detect_probability_delta_factor, 0.0, 14) \
  X(double, inertia_moment_delta_factor, 25.0, 7) \
  X(double, kick_power_rate_delta_max, 0.0, 14) \
  X(double, kick_power_rate_delta_min, 0.0, 14) \
  X(double, kick_rand_delta_factor, 1.0, 7) \
  X(double, kickable_margin_delta_max, 0.1, 7) \
  X(double, kickable_margin_delta_min, -0.1, 7) \
  X(double, new_dash_power_rate_delta_max, 0.0008, 8) \
  X(double, new_dash_power_rate_delta_min, -0.0012, 8) \
  X(double, new_stamina_inc_max_delta_factor, -6000.0, 8) \
  X(double, player_decay_delta_max, 0.1, 7) \
  X(double, player_decay_delta_min, -0.1, 7) \
  X(double, player_size_delta_factor, -100.0, 7) \
  X(double, player_speed_max_delta_max, 0.0, 7) \
  X(double, player_speed_max_delta_min, 0.0, 7) \
  X(int, player_types, 18, 7) \
  X(int, pt_max, 1, 7) \
  X(int, random_seed, -1, 8) \
  X(double, stamina_inc_max_delta_factor, 0.0, 7) \
  X(int, subs_max, 3, 7)
// clang-format on
