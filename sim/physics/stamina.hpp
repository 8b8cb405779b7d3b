#pragma once

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "sim/world/player.hpp"

namespace hamr::sim::physics {

// The end-of-step stamina, recovery, effort and capacity update of §5.10 for
// one player of type `type`. Mutates only those four fields.
void update_stamina(const rcss::params::ServerParams& params,
                    const rcss::params::PlayerType& type, world::Player& player);

}  // namespace hamr::sim::physics
