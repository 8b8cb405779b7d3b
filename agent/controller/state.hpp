#pragma once

#include "agent/world/world_state.hpp"

namespace hamr::agent::controller {

// What behaviors read to decide: the robot's view of the world this cycle.
// Behaviors never see a wall clock; `State::cycle` is their only time.
using State = world::WorldState;

}  // namespace hamr::agent::controller
