#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace hamr::cli::render {

// Human-readable text for the manager's robot resources. Pure functions.

// `robot list`: one row per robot, or "no robots" for an empty list; a
// robot whose restart waits for a stoppage is "…, restart pending" in the
// table and has a line after it with the reason. Its position and stamina
// are the last monitor frame's (the only source for an external team's
// robots, which send no telemetry).
[[nodiscard]] std::string robot_list(const nlohmann::json& list);
// A robot's `position` {x, y} in metres as "-12.3, 4.0"; "-" without one
// (the API gives it while the match runs only).
[[nodiscard]] std::string robot_position(const nlohmann::json& robot);
// After `robot kill` / `robot restart`: "left-7: kill requested (state
// killed, pid 1234)"; `action` is "kill" or "restart". A pending restart
// adds "left-7: restart pending: REASON".
[[nodiscard]] std::string robot_action(const nlohmann::json& robot, std::string_view action);
// A robot's exit: "code 0 at cycle 812", "signal 9 at cycle 812", "-".
[[nodiscard]] std::string robot_exit(const nlohmann::json& exit);

}  // namespace hamr::cli::render
