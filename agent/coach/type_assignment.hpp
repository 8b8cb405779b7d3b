#pragma once

#include <string_view>
#include <vector>

#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

namespace hamr::agent::coach {

// What a heterogeneous type is worth on the pitch, from the server's
// movement and stamina model (the same equations hamr-sim and rcssserver
// run), so that types can be compared by the job a player does.
struct TypeFigures {
  int id = 0;
  // min(player_speed_max, max_dash_power·dash_power_rate·effort_max /
  // (1 − player_decay)): the speed full-power dashes settle at.
  double top_speed = 0.0;
  // Metres covered in kSprintCycles full-power dashes from rest (speed
  // capped at player_speed_max, decaying by player_decay): how quickly the
  // type gets to a ball a few metres away, acceleration and top speed in one
  // figure.
  double sprint_distance = 0.0;
  // Stamina spent per cycle holding top_speed, net of the stamina_inc_max
  // recovered per cycle: the power that keeps the speed
  // (top_speed·(1 − decay)/(dash_power_rate·effort_max), at most
  // max_dash_power) minus stamina_inc_max. At or below 0 the type can run
  // at top speed for ever.
  double stamina_cost = 0.0;
};

// Cycles of the sprint TypeFigures::sprint_distance measures.
inline constexpr int kSprintCycles = 10;

TypeFigures figures_of(const rcss::params::PlayerType& type,
                       const rcss::params::ServerParams& server);

// What a uniform number does in HAMR's formations (agent/sequencer's
// tables): the role it has in most of the five open-play formations by its
// base x (x ≥ −5 forward, x ≥ −25 midfielder, else defender); unum 1 is the
// goalie. With today's tables: 2–5 defenders, 6–7 midfielders, 8–11
// forwards.
enum class Role { Goalie, Defender, Midfielder, Forward };
std::string_view to_string(Role role);
Role role_of(int unum);

struct TypeChoice {
  int unum = 0;
  int type = 0;
  Role role = Role::Goalie;
  friend bool operator==(const TypeChoice&, const TypeChoice&) = default;
};

// The online coach's rule for the team's heterogeneous types, chosen once
// before the kick-off. `types` are the server's types (index = id, type 0
// the default), `unums` the uniform numbers on the pitch, `goalie` the
// goalie's number. The goalie keeps the default type (speed matters little
// in the box). Then, with every type used at most player_param.pt_max times
// a team (type 0 included, unless allow_mult_default_type; the goalie's
// counts):
//   1. forwards, front to back (11, 10, …), take the best sprinters
//      (largest sprint_distance; ties by top_speed, then the lower
//      stamina_cost, then the lower id): they race defenders to through
//      balls;
//   2. defenders take the best sprinters left: they race the opponents'
//      forwards to the same balls;
//   3. midfielders take the types with the most endurance left (lowest
//      stamina_cost; ties by sprint_distance, then id): they run between
//      the boxes all game.
// A player no type is left for keeps the default type (not listed).
// Returns one choice per listed player, goalie first, in pick order.
std::vector<TypeChoice> assign_types(const std::vector<rcss::params::PlayerType>& types,
                                     const rcss::params::ServerParams& server,
                                     const rcss::params::PlayerParams& player,
                                     const std::vector<int>& unums, int goalie);

}  // namespace hamr::agent::coach
