#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sim/world/world.hpp"

namespace hamr::sim::match {

// How a match ended, as hamr-sim reports it on stdout and in the result
// file. A plain value.
struct MatchResult {
  struct TeamResult {
    std::string name;  // "" when no team connected
    int score = 0;
    int penalty_scored = 0;
    int penalty_missed = 0;
    int says = 0;  // say commands the team's players made
  };

  std::array<TeamResult, 2> teams;  // left, right
  int cycles = 0;                   // the game time at the end
  std::uint32_t seed = 0;
  std::string game_log;  // final RCG path, "" when not logging
  std::string text_log;  // final RCL path, "" when not logging

  // The result as it stands in `world`.
  static MatchResult from_world(const world::World& world, std::uint32_t seed);

  // rcssserver's summary line, `Score: L - R`.
  [[nodiscard]] std::string score_line() const;

  // One line of JSON, e.g.
  // {"left":{"name":"A","score":2,"penalty_scored":0,"penalty_missed":0,"says":10},
  //  "right":{…},"cycles":6000,"seed":7,"game_log":"…","text_log":"…"}
  [[nodiscard]] std::string to_json() const;
};

}  // namespace hamr::sim::match
