#pragma once

#include <nlohmann/json.hpp>

namespace hamr::server::experiment {

// The report's `by_kills` (docs/api.md, Experiments): the arms whose faults
// kill k robots of the studied team, pooled per (studied architecture, k),
// in order of architecture as first met in the plan, then k. Each row:
// {"architecture", "k", "arms" (their names), "n" (finished games),
// "mean_goal_diff", "task_completion" (completed / injected tasks),
// "median_reaward_cycles" (median over every kill's re-award delay),
// "kills_not_reawarded", "studied_messages_per_game" ({"sent", "heard",
// "blocked"}: the studied team's mean over the pooled finished games)}; a
// value that has no data is null. `plan` is the
// experiment's plan document, `arms` the report's arms (with `goal_diffs`
// and `outcomes`), index for index. Empty when no arm kills.
[[nodiscard]] nlohmann::json kill_summary(const nlohmann::json& plan, const nlohmann::json& arms);

}  // namespace hamr::server::experiment
