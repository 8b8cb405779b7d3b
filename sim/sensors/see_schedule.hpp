#pragma once

#include <array>

#include "rcss/params/server_params.hpp"
#include "sim/world/player.hpp"

namespace hamr::sim::sensors {

// Decides when each player slot is due a `see` (rcssserver's per-player
// visual send counter, §3.1.1). One instance per match, owned by the match
// loop; not thread-safe.
//
// The caller asks once per *visual tick* of the player's mode: for an async
// player (synch_see off) at every async visual tick (send_step/4 = 37.5 ms),
// for a synch-see player once per cycle right after sense_body. The counter
// of the slot advances at each question and the see is due when it reaches
// see_interval(); it then restarts at zero.
class SeeSchedule {
 public:
  // True when `player` (slot index side_index·11 + unum − 1) gets a see at
  // this tick; advances the slot's counter.
  [[nodiscard]] bool is_see_due(int slot, const world::Player& player);

  // Restarts the counter of `slot` (a new client took it).
  void reset(int slot);

 private:
  std::array<int, 22> counts_{};
};

// Ticks between two sees: synch see 1/2/3 cycles for narrow/normal/wide;
// async 2/4/8 visual ticks, halved for low quality.
int see_interval(const world::Player& player);

// Full width of the view cone in radians: async visible_angle·½/1/2,
// synch see visible_angle·⅔/4⁄3/2 for narrow/normal/wide.
double visible_angle(const rcss::params::ServerParams& params, const world::Player& player);

}  // namespace hamr::sim::sensors
