#include "agent/world/world_state.hpp"

#include <cstddef>

namespace hamr::agent::world {

namespace {

std::optional<PlayerEstimate> lookup(const std::array<PlayerEstimate, WorldState::kTeamSize>& team,
                                     int unum) {
  if (unum < 1 || unum > WorldState::kTeamSize) {
    return std::nullopt;
  }
  return team[static_cast<std::size_t>(unum - 1)];
}

}  // namespace

std::optional<PlayerEstimate> WorldState::teammate(int unum) const { return lookup(teammates, unum); }

std::optional<PlayerEstimate> WorldState::opponent(int unum) const { return lookup(opponents, unum); }

const PlayerEstimate& WorldState::self() const {
  return teammates[static_cast<std::size_t>(self_unum - 1)];
}

}  // namespace hamr::agent::world
