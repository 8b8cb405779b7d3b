#pragma once

#include <optional>
#include <string>

#include "rcss/side.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Who looks: the trainer (nullopt) or the online coach of a side. The online
// coach sees the opponents under fixed_teamname_l/r when those are set.
using CoachViewer = std::optional<rcss::Side>;

// Appends `(see_global TIME ((g r) 52.5 0) ((g l) -52.5 0) ((b) X Y VX VY)
// ((p "TEAM" N [goalie]) X Y VX VY BODY NECK [POINT] [t|k|f] [r|y]) …)` for a
// coach of protocol `version` (§8; v14+ flags and cards, v13 tackle flag,
// v8+ pointing direction). Global, unmirrored values; connected players only.
void render_see_global(std::string& out, const world::World& world, int version,
                       CoachViewer viewer);

// Appends the `(ok look TIME …)` reply: the same objects as see_global.
void render_look(std::string& out, const world::World& world, int version, CoachViewer viewer);

}  // namespace hamr::sim::sensors
