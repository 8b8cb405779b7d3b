#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "rcss/side.hpp"
#include "server/api/api_error.hpp"
#include "server/store/robot_id.hpp"

namespace hamr::server::api {

// A validated POST /matches/{id}/tasks body: a task for one side's robots,
// kinds and params exactly as hamr-agent's inject_task takes them
// (docs/telemetry.md). `params` is normalised to the fields the kind uses.
// `robot`, when set, is the only robot the task is handed to.
struct TaskRequest {
  rcss::Side side = rcss::Side::Left;
  std::string kind;
  nlohmann::json params = nlohmann::json::object();
  int priority = 0;
  int deadline_cycles = 0;
  int robots_needed = 1;
  std::optional<store::RobotId> robot;

  // The control line for a robot's stdin: {"type":"inject_task","id":..,..}.
  [[nodiscard]] std::string inject_line(int id) const;
};

// Validates a task body. `side` may be left out when `robot` names one (it is
// taken from the robot); when both are given they must agree. Every problem
// is a detail of a 400 request.invalid error. Never throws.
[[nodiscard]] tl::expected<TaskRequest, ApiError> parse_task_request(const nlohmann::json& body);

// {"type":"cancel_task","id":..}.
[[nodiscard]] std::string cancel_line(int id);

}  // namespace hamr::server::api
