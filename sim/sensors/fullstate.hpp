#pragma once

#include <string>

#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Appends `(fullstate TIME …)` for `player` (sent with sense_body when
// fullstate_l/fullstate_r is on for its side, §3.4), in its protocol
// version: the v8+ format, rcssserver's v5 format for v5–v7, nothing below
// v5. Global, unmirrored values; from v8 the score lists the player's own
// team first. No trailing NUL.
void render_fullstate(std::string& out, const world::World& world, const world::Player& player);

}  // namespace hamr::sim::sensors
