#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/world/ball.hpp"
#include "sim/world/player.hpp"

namespace hamr::sim::world {

// One team: the name that connected first on its side, score and penalty
// shoot-out tallies, substitutions used.
struct Team {
  std::string name;  // empty until a player of the team connects
  int score = 0;
  int penalty_scored = 0;
  int penalty_missed = 0;
  int substitutions = 0;  // substitutions made after the first kick-off
  int say_count = 0;  // every say a player of this team made
  // Per type id: how many players of this type entered the match (pt_max).
  std::vector<int> type_uses;
};

// Player-type limits of `player_param` that the simulation enforces
// (rcssserver PlayerParam subs_max, pt_max, allow_mult_default_type).
struct SubstitutionRules {
  int subs_max = 3;
  int pt_max = 1;
  bool allow_mult_default_type = false;
};

// The whole state of a match, and nothing else: no sockets, no clock. The
// simulation step, the referee rules and the command handlers read and
// mutate it; sensors and loggers only read. Not thread-safe: one thread owns
// a World.
//
// Player slots are fixed: index = side_index·11 + unum − 1.
struct World {
  rcss::params::ServerParams params;
  std::vector<rcss::params::PlayerType> player_types;  // index = type id

  Ball ball;
  std::array<Player, 22> players;
  std::array<Team, 2> teams;
  SubstitutionRules substitution_rules;

  rcss::PlayMode play_mode = rcss::PlayMode::BeforeKickOff;
  int time = 0;           // game cycle
  int stoppage_time = 0;  // cycles spent at this `time` (before kick-off, stoppages)
  int half = 1;           // 1, 2, then extra halves

  // The goalie holding the caught ball (slot index), during the free kick
  // after a catch; the step keeps the ball in front of that goalie.
  std::optional<std::size_t> ball_holder;
  // The first kick-off of the match happened (type assignment, subs limits).
  bool kicked_off = false;

  // The one random generator of the match: physics noise, random object
  // order, referee placements. Seeded once, so a seed and the same client
  // commands give the same match.
  std::mt19937 rng;

  Player& player(rcss::Side side, int unum) {
    return players[static_cast<std::size_t>(rcss::side_index(side) * 11 + unum - 1)];
  }
  const Player& player(rcss::Side side, int unum) const {
    return players[static_cast<std::size_t>(rcss::side_index(side) * 11 + unum - 1)];
  }
  Team& team(rcss::Side side) { return teams[static_cast<std::size_t>(rcss::side_index(side))]; }
  const Team& team(rcss::Side side) const {
    return teams[static_cast<std::size_t>(rcss::side_index(side))];
  }
  Player& player_at(std::size_t index) { return players[index]; }
  static std::size_t index_of(rcss::Side side, int unum) {
    return static_cast<std::size_t>(rcss::side_index(side) * 11 + unum - 1);
  }
  const rcss::params::PlayerType& type_of(const Player& p) const {
    return player_types[static_cast<std::size_t>(p.type)];
  }
};

}  // namespace hamr::sim::world
