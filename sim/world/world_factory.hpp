#pragma once

#include <cstdint>
#include <vector>

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/side.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::world {

// A fresh match: `params`, `types` (type 0 first; if empty, one default type
// is made from `params`), the random generator seeded with `seed`, all 22
// slots set to their side and unum, unconnected, at their off-pitch
// positions with full stamina, effort, recovery and capacity; ball centred,
// before_kick_off, time 0.
World make_world(const rcss::params::ServerParams& params,
                 std::vector<rcss::params::PlayerType> types, std::uint32_t seed);

// Puts the player of `side`/`unum` on the pitch for a newly connected client
// (init or reconnect): connected, goalie flag, protocol version, state reset
// (reset_player_state), placed at its off-pitch position facing 0. Returns
// the slot.
Player& connect_player(World& world, rcss::Side side, int unum, bool goalie, int version);

// Removes the client from the slot (bye, disconnect): unconnected, not the
// goalie, back at the off-pitch position with zero velocity. If it held the
// ball, the ball is released. The type is kept (rcssserver keeps it).
void disconnect_player(World& world, rcss::Side side, int unum);

// Resets the per-player state of a (re)joining player: velocities,
// accelerations, angles, pending dashes, stamina/effort/recovery/capacity to
// the initial values of the player's type, view mode, arm, attention, focus,
// tackle/foul/catch counters, cards, state bits and collision flags.
// Command counters and type are kept.
void reset_player_state(const World& world, Player& player);

// Gives `player` full stamina, recovery 1, effort = effort_max of its type
// and full capacity (kick-off of a normal half, trainer recover, substitution).
void fully_recover(const World& world, Player& player);

}  // namespace hamr::sim::world
