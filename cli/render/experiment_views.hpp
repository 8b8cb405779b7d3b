#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hamr::cli::render {

// Human-readable text for the manager's experiment resources (docs/api.md,
// Experiments): the experiment object, its list, its report. Pure
// functions of the API's JSON; fields the API leaves out print as "-".

// After `experiment run`: "experiment 3 aa running: 30 games in 1 arm, 2 at
// a time, seed 7", then a "warning: …" line for each of its `warnings`.
[[nodiscard]] std::string experiment_created(const nlohmann::json& experiment);
// After `experiment stop`: "experiment 3: stopped (4 of 30 games done, …)".
[[nodiscard]] std::string experiment_stopping(const nlohmann::json& experiment);
// After `experiment import`: one line per bundle ("shard 0 of 4: 3 games
// imported, 0 already there, 0 not played (/data/shard-0)"), then the
// experiment's state ("experiment 5 small finished: 12 of 12 games done").
[[nodiscard]] std::string experiment_imported(const nlohmann::json& result);
// `experiment plans`: one row per ready-made plan (name, studied team,
// arms, games in all, the arms' names).
[[nodiscard]] std::string experiment_plans(const nlohmann::json& plans);
// `experiment list`: one row per experiment, or "no experiments".
[[nodiscard]] std::string experiment_list(const nlohmann::json& list);
// `experiment show`: the experiment's fields, then one row per game.
[[nodiscard]] std::string experiment_details(const nlohmann::json& experiment);
// `experiment report --format table`: per arm n, mean, sd, se, the t and
// bootstrap intervals, χ², Shapiro-Wilk, with the thesis' Table 5.2 mean and
// sd (and Table 5.4's χ²) beside each arm that reproduces one of its
// configurations; then the comparisons (z of eq. 5.3 beside Table 5.6's,
// Welch and Mann-Whitney with Holm, Cohen's d).
[[nodiscard]] std::string experiment_report(const nlohmann::json& report);

// "4 of 30 games done" (finished), running, pending (failed and stopped
// when any): the experiment object's `progress`.
[[nodiscard]] std::string progress_counts(const nlohmann::json& progress);
// One progress line of `experiment run --wait`: a bar of `width` cells of
// the games over (finished, failed or stopped), the counts, and the ETA
// ("ETA 3m 12s", or "ETA -" before a game ended).
[[nodiscard]] std::string progress_line(const nlohmann::json& progress,
                                        std::optional<long> eta_seconds, int width = 20);

}  // namespace hamr::cli::render
