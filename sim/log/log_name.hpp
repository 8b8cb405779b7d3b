#pragma once

#include <array>
#include <ctime>
#include <string>
#include <string_view>

#include "sim/world/world.hpp"

namespace hamr::sim::log {

// Online-coach names per side (index side_index; empty = none), part of the
// final log name.
using CoachNames = std::array<std::string, 2>;

// rcssserver's `LEFT[_COACH]_SCORE[_PEN[w]]-vs-RIGHT[_COACH]_SCORE[_PEN[w]]`
// (§10.1): penalty scores (w for the winner) only when the match ended level
// and both teams took penalties; `null` for a side without a team.
std::string team_name_score(const world::World& world, const CoachNames& coaches);

// The path a log is written to while the match runs: `dir`/`fixed_name`
// when `fixed`, else `dir`/incomplete, then `suffix` (`dir` gets a trailing
// '/' if it has none), as rcssserver does.
std::string open_log_path(const std::string& dir, bool fixed, const std::string& fixed_name,
                          std::string_view suffix);

// The path a finished log is renamed to: `dir`/[strftime(date_format, start)
// when `dated`]team_name_score`suffix` (`dir` gets a trailing '/' if it has
// none). `start` is the local time of the match start.
std::string final_log_path(const std::string& dir, bool dated, const std::string& date_format,
                           const std::tm& start, const std::string& name_score,
                           const std::string& suffix);

}  // namespace hamr::sim::log
