#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace hamr::cli::render {

// Human-readable text for the manager's match resources (contract: match
// object, match list, summary, health). Pure functions of the API's JSON;
// fields the API leaves out print as "-".

// After `match start`: "match 3 starting: HAMR (hamr) vs Reactive (reactive), seed 7".
[[nodiscard]] std::string match_created(const nlohmann::json& match);
// After `match stop`: "match 3: stop requested (status running)".
[[nodiscard]] std::string match_stopping(const nlohmann::json& match);
// `match list`: one row per match, or "no matches" when the page is empty.
[[nodiscard]] std::string match_list(const nlohmann::json& list);
// `match show`: every field of one match.
[[nodiscard]] std::string match_details(const nlohmann::json& match);
// `summary`: score, cycles, messages per side and layer, tasks, kills.
[[nodiscard]] std::string match_summary(const nlohmann::json& summary);
// `health`: "manager ok, version 0.1.0, 1 match running".
[[nodiscard]] std::string health(const nlohmann::json& health);

}  // namespace hamr::cli::render
