#pragma once

#include <string>

#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Appends `(sense_body TIME …)` for `player` in its protocol version
// (player.version, 7–19): every field of §3.2 the version has, angles
// truncated toward zero where rcssserver truncates (head_angle, speed
// direction). No trailing NUL. Reads `world` only.
void render_sense_body(std::string& out, const world::World& world, const world::Player& player);

}  // namespace hamr::sim::sensors
