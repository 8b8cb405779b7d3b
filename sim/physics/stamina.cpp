#include "sim/physics/stamina.hpp"

#include <algorithm>

namespace hamr::sim::physics {

void update_stamina(const rcss::params::ServerParams& params,
                    const rcss::params::PlayerType& type, world::Player& player) {
  if (player.stamina <= params.recover_dec_thr * params.stamina_max) {
    player.recovery = std::max(params.recover_min, player.recovery - params.recover_dec);
  }
  if (player.stamina <= params.effort_dec_thr * params.stamina_max) {
    if (player.effort > type.effort_min) {
      player.effort -= params.effort_dec;
    }
    player.effort = std::max(player.effort, type.effort_min);
  }
  if (player.stamina >= params.effort_inc_thr * params.stamina_max &&
      player.effort < type.effort_max) {
    player.effort = std::min(type.effort_max, player.effort + params.effort_inc);
  }

  double inc = std::min(player.recovery * type.stamina_inc_max, params.stamina_max - player.stamina);
  if (params.stamina_capacity >= 0.0) {
    inc = std::min(inc, player.capacity);
  }
  player.stamina = std::min(params.stamina_max, player.stamina + inc);
  if (params.stamina_capacity >= 0.0) {
    player.capacity = std::max(0.0, player.capacity - inc);
  }
}

}  // namespace hamr::sim::physics
