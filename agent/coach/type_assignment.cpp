#include "agent/coach/type_assignment.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

#include "agent/sequencer/formation.hpp"

namespace hamr::agent::coach {

namespace {

using rcss::params::PlayerType;
using sequencer::Formation;
using sequencer::FormationKind;

// Base x at or above which a formation's player is a forward, a midfielder.
constexpr double kForwardX = -5.0;
constexpr double kMidfieldX = -25.0;

Role role_in(const Formation& formation, int unum) {
  const double x = formation.base(unum).x();
  if (x >= kForwardX) {
    return Role::Forward;
  }
  return x >= kMidfieldX ? Role::Midfielder : Role::Defender;
}

// Types still free, with their figures, and how often each id may be used.
struct Pool {
  std::vector<TypeFigures> figures;
  std::vector<int> left;  // index = id

  bool available(int id) const { return left[static_cast<std::size_t>(id)] > 0; }
  void take(int id) { --left[static_cast<std::size_t>(id)]; }
};

// The best available type by `better`, or -1 when none is left.
template <typename Better>
int best(const Pool& pool, Better better) {
  const TypeFigures* chosen = nullptr;
  for (const TypeFigures& f : pool.figures) {
    if (pool.available(f.id) && (chosen == nullptr || better(f, *chosen))) {
      chosen = &f;
    }
  }
  return chosen == nullptr ? -1 : chosen->id;
}

bool faster(const TypeFigures& a, const TypeFigures& b) {
  if (a.sprint_distance != b.sprint_distance) {
    return a.sprint_distance > b.sprint_distance;
  }
  if (a.top_speed != b.top_speed) {
    return a.top_speed > b.top_speed;
  }
  if (a.stamina_cost != b.stamina_cost) {
    return a.stamina_cost < b.stamina_cost;
  }
  return a.id < b.id;
}

bool more_enduring(const TypeFigures& a, const TypeFigures& b) {
  if (a.stamina_cost != b.stamina_cost) {
    return a.stamina_cost < b.stamina_cost;
  }
  if (a.sprint_distance != b.sprint_distance) {
    return a.sprint_distance > b.sprint_distance;
  }
  return a.id < b.id;
}

}  // namespace

TypeFigures figures_of(const PlayerType& type, const rcss::params::ServerParams& server) {
  TypeFigures f;
  f.id = type.id;
  f.top_speed = std::min(type.player_speed_max, type.reachable_speed(server));
  const double accel = server.max_dash_power * type.dash_power_rate * type.effort_max;
  double speed = 0.0;
  for (int cycle = 0; cycle < kSprintCycles; ++cycle) {
    speed = std::min(speed + accel, type.player_speed_max);
    f.sprint_distance += speed;
    speed *= type.player_decay;
  }
  const double keep_power = std::min(
      server.max_dash_power,
      f.top_speed * (1.0 - type.player_decay) / (type.dash_power_rate * type.effort_max));
  f.stamina_cost = keep_power - type.stamina_inc_max;
  return f;
}

std::string_view to_string(Role role) {
  switch (role) {
    case Role::Goalie:
      return "goalie";
    case Role::Defender:
      return "defender";
    case Role::Midfielder:
      return "midfielder";
    case Role::Forward:
      return "forward";
  }
  return "";
}

Role role_of(int unum) {
  if (unum <= 1 || unum > Formation::kPlayers) {
    return Role::Goalie;
  }
  constexpr std::array kOpenPlay = {FormationKind::F424, FormationKind::F442, FormationKind::F433,
                                    FormationKind::F334, FormationKind::F244};
  std::array<int, 4> votes{};
  for (const FormationKind kind : kOpenPlay) {
    ++votes[static_cast<std::size_t>(role_in(Formation::of(kind), unum))];
  }
  // Most votes; a tie goes to the more forward role (the later enumerator).
  Role role = Role::Defender;
  for (const Role candidate : {Role::Midfielder, Role::Forward}) {
    if (votes[static_cast<std::size_t>(candidate)] >= votes[static_cast<std::size_t>(role)]) {
      role = candidate;
    }
  }
  return role;
}

std::vector<TypeChoice> assign_types(const std::vector<PlayerType>& types,
                                     const rcss::params::ServerParams& server,
                                     const rcss::params::PlayerParams& player,
                                     const std::vector<int>& unums, int goalie) {
  Pool pool;
  pool.left.assign(types.size(), std::max(player.pt_max, 0));
  for (std::size_t id = 0; id < types.size(); ++id) {
    TypeFigures f = figures_of(types[id], server);
    f.id = static_cast<int>(id);
    pool.figures.push_back(f);
  }
  if (!types.empty() && player.allow_mult_default_type) {
    pool.left[0] = static_cast<int>(unums.size());
  }

  std::vector<TypeChoice> choices;
  const auto give = [&](int unum, Role role, int id) {
    if (id >= 0) {
      pool.take(id);
      choices.push_back({unum, id, role});
    }
  };
  if (std::find(unums.begin(), unums.end(), goalie) != unums.end() && !types.empty() &&
      pool.available(0)) {
    give(goalie, Role::Goalie, 0);
  }
  std::vector<int> field;
  for (const int unum : unums) {
    if (unum != goalie) {
      field.push_back(unum);
    }
  }
  // Front to back within a role: the higher number plays further up.
  std::sort(field.begin(), field.end(), std::greater<>());
  for (const Role role : {Role::Forward, Role::Defender, Role::Midfielder}) {
    for (const int unum : field) {
      // A number that is not the goalie's but the formations' goalie's
      // (a team whose goalie wears another number) defends.
      const Role own = role_of(unum) == Role::Goalie ? Role::Defender : role_of(unum);
      if (own != role) {
        continue;
      }
      give(unum, role,
           role == Role::Midfielder ? best(pool, more_enduring) : best(pool, faster));
    }
  }
  return choices;
}

}  // namespace hamr::agent::coach
