#pragma once

#include <string>

#include <tl/expected.hpp>

#include "rcss/params/server_params.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::params {

// One heterogeneous player type (rcssserver `HeteroPlayer`): the physical
// constants that differ between types, plus the observation lengths (v18)
// and see-noise rates (v19) every type carries. Type 0 always holds the
// server's defaults (`from_defaults`); types 1…player_types−1 are drawn from
// a seed (see hetero_generator.hpp). A plain value, freely copied.
struct PlayerType {
  // √(105² + 68²): the pitch diagonal, rcssserver's default for the
  // "max observation" and team lengths.
  static constexpr double kPitchDiagonal = 125.0959631642844;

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
  // v14
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;
  // v18: how far unum/team names and ball/flag velocities are seen.
  double unum_far_length = 20.0;
  double unum_too_far_length = 40.0;
  double team_far_length = kPitchDiagonal;
  double team_too_far_length = kPitchDiagonal;
  double player_max_observation_length = kPitchDiagonal;
  double ball_vel_far_length = 20.0;
  double ball_vel_too_far_length = 40.0;
  double ball_max_observation_length = kPitchDiagonal;
  double flag_chg_far_length = 20.0;
  double flag_chg_too_far_length = 40.0;
  double flag_max_observation_length = kPitchDiagonal;
  // v19: see distance noise (copied from the server parameters).
  double dist_noise_rate = 0.0125;
  double focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125;
  double land_focus_dist_noise_rate = 0.00125;

  // The default type (id 0) for `server`.
  static PlayerType from_defaults(const ServerParams& server);

  // `(player_type (id N)(player_speed_max …)…)` for a client of protocol
  // `version`: the fixed rcssserver field order, the v14 fields from version
  // 14, the observation lengths from 18, the noise rates from 19; numbers as
  // rcssserver prints them.
  [[nodiscard]] std::string to_message(int version) const;

  // Reads a `(player_type (id N)…)` message (the agent side). Fields the
  // message lacks (older protocol) keep their defaults, unknown fields are
  // skipped; a missing id or a malformed value is an error.
  [[nodiscard]] static tl::expected<PlayerType, std::string> from_message(
      const sexpr::Value& message);

  // Kickable distance between player and ball centres.
  double kickable_area(const ServerParams& server) const {
    return player_size + server.ball_size + kickable_margin;
  }
  // Speed reached by dashing at full power forever.
  double reachable_speed(const ServerParams& server) const {
    return server.max_dash_power * dash_power_rate * effort_max / (1.0 - player_decay);
  }

  friend bool operator==(const PlayerType&, const PlayerType&) = default;
};

}  // namespace hamr::rcss::params
