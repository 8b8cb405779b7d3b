#include "server/experiment/shard.hpp"

namespace hamr::server::experiment {

std::vector<GameSpec> shard_games(const Plan& plan, int shard, int of) {
  std::vector<GameSpec> mine;
  if (of < 1 || shard < 0 || shard >= of) {
    return mine;
  }
  const std::vector<GameSpec> all = plan_games(plan);
  for (std::size_t g = static_cast<std::size_t>(shard); g < all.size();
       g += static_cast<std::size_t>(of)) {
    mine.push_back(all[g]);
  }
  return mine;
}

}  // namespace hamr::server::experiment
