#pragma once

#include <vector>

#include "server/experiment/plan.hpp"

namespace hamr::server::experiment {

// Which games of a plan one shard of N plays (docs/bundles.md): game g, its
// index in plan_games order (arm by arm, game by game), belongs to shard
// g mod N. So every game is in exactly one shard of N, a game's shard
// depends only on the plan and N (never on which shards run, where or
// when), and the arms spread evenly over the shards. Each game keeps the
// seed and side plan_games gives it, exactly as a local run plays it.
// Empty for a shard outside 0..N-1 or N < 1.
[[nodiscard]] std::vector<GameSpec> shard_games(const Plan& plan, int shard, int of);

}  // namespace hamr::server::experiment
