#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "rcss/format/number.hpp"
#include "rcss/geometry/angles.hpp"
#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Small helpers shared by the sensor and log renderers: rcssserver's
// arithmetic (rint-based quantisation, truncated or rounded degrees) and
// appending numbers to a reused string. Stateless.

// rcssserver's EPS.
inline constexpr double kEps = 1.0e-10;

// `value` rounded to a multiple of `step` with rint (ties to even), as
// rcssserver's Quantize; `value` unchanged for a step below kEps.
inline double quantize(double value, double step) {
  return step < kEps ? value : std::nearbyint(value / step) * step;
}

// Radians to whole degrees truncated toward zero (rcssserver Rad2IDeg).
inline int truncated_degrees(double radians) {
  return static_cast<int>(radians * rcss::geometry::kRadToDeg);
}

// Radians to whole degrees rounded with rint (rcssserver Rad2IDegRound).
inline int rounded_degrees(double radians) {
  return static_cast<int>(std::nearbyint(radians * rcss::geometry::kRadToDeg));
}

// Numbers exactly as rcssserver's ostreams print them (rcss::format).
using rcss::format::append_number;

// Appends an integer in decimal.
inline void append_int(std::string& out, int value) { rcss::format::append_integer(out, value); }

// Appends ' ' then the number.
inline void append_sp(std::string& out, double value) {
  out.push_back(' ');
  append_number(out, value);
}
inline void append_sp_int(std::string& out, int value) {
  out.push_back(' ');
  append_int(out, value);
}

// The view-width word of sense_body/fullstate: narrow, normal, wide.
std::string_view view_width_name(world::ViewWidth width);

// "high" or "low".
std::string_view view_quality_name(world::ViewQuality quality);

// The team name `viewer_side` sees for the team of `side`: its real name for
// the viewer's own team or a neutral viewer (nullopt), fixed_teamname_l/r
// for the other team when that parameter is set.
const std::string& shown_team_name(const world::World& world, rcss::Side side,
                                   std::optional<rcss::Side> viewer_side);

// Appends a player's v6+ name `(p "TEAM" UNUM[ goalie])`, or the long form
// `(player TEAM UNUM)` when `long_name`.
void append_player_name(std::string& out, const world::World& world, const world::Player& p,
                        std::optional<rcss::Side> viewer_side, bool long_name);

}  // namespace hamr::sim::sensors
