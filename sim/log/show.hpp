#pragma once

#include <string>
#include <string_view>

#include "sim/world/world.hpp"

namespace hamr::sim::log {

// Appends the monitor frame `(show TIME (pm ID) (tm L R SL SR [PEN…]) ((b) …)
// ((l 1) …) … ((r 11) …))` for monitor protocol `version` 3, 4 or 5 (§9.2):
// v3 three stamina values and 11 counts, v4 adds the capacity, v5 the focus
// point and the change_focus count. All 22 slots, disabled ones with state 0.
// No trailing NUL.
void render_show(std::string& out, const world::World& world, int version);

// The same frame without `(pm …)` and `(tm …)`: the RCG show line. `version`
// is the monitor version whose player format it uses (RCG v6 → 5, v5 → 4,
// v4 → 3).
void render_show_body(std::string& out, const world::World& world, int version);

// Appends `(msg TIME BOARD "TEXT")` (BOARD 1 = message board, 2 = log board).
void render_msg(std::string& out, int time, int board, std::string_view text);

// Appends `(playmode TIME MODE)` (RCG line).
void render_playmode(std::string& out, const world::World& world);

// Appends `(team TIME NAME_L NAME_R SCORE_L SCORE_R [PSL PML PSR PMR])` (RCG
// line; penalty tallies once a penalty was taken; `null` for a missing name).
void render_team(std::string& out, const world::World& world);

}  // namespace hamr::sim::log
