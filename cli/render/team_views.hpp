#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace hamr::cli::render {

// `team list`: the manager's named teams (GET /api/v1/teams), one row each —
// name, team name, kind (command, or the hamr-agent architecture), players
// and the binary with "(missing)" when it is not an executable file — or a
// hint at --teams when there are none.
[[nodiscard]] std::string team_list(const nlohmann::json& list);

}  // namespace hamr::cli::render
