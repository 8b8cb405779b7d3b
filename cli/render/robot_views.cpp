#include "cli/render/robot_views.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cli/render/table.hpp"
#include "cli/render/text.hpp"

namespace hamr::cli::render {

std::string robot_exit(const nlohmann::json& exit) {
  if (!exit.is_object()) {
    return "-";
  }
  std::string how;
  if (const auto it = exit.find("signal"); it != exit.end() && !it->is_null()) {
    how = fmt::format("signal {}", cell(*it));
  } else {
    how = fmt::format("code {}", field(exit, "code"));
  }
  if (const auto it = exit.find("cycle"); it != exit.end() && !it->is_null()) {
    how += fmt::format(" at cycle {}", cell(*it));
  }
  return how;
}

std::string robot_position(const nlohmann::json& robot) {
  const auto position =
      robot.is_object() ? robot.value("position", nlohmann::json()) : nlohmann::json();
  if (!position.is_object() || !position.value("x", nlohmann::json()).is_number() ||
      !position.value("y", nlohmann::json()).is_number()) {
    return "-";
  }
  // Rounded to the decimetre first, so a coordinate just below zero reads
  // 0.0, not -0.0 (adding +0.0 turns -0.0 into 0.0).
  const auto decimetres = [](double metres) { return std::round(metres * 10.0) / 10.0 + 0.0; };
  return fmt::format("{:.1f}, {:.1f}", decimetres(position["x"].get<double>()),
                     decimetres(position["y"].get<double>()));
}

std::string robot_list(const nlohmann::json& list) {
  const auto items =
      list.is_object() ? list.value("items", nlohmann::json::array()) : nlohmann::json::array();
  if (!items.is_array() || items.empty()) {
    return "no robots\n";
  }
  Table table({"ROBOT", "TEAM", "ROLE", "STATE", "PID", "RESTARTS", "LAST CYCLE", "TASK",
               "POSITION", "STAMINA", "EXIT"});
  for (const std::size_t c : {4U, 5U, 6U, 7U, 8U, 9U}) {
    table.align_right(c);
  }
  std::string pending;
  for (const auto& robot : items) {
    std::string state = field(robot, "state");
    if (robot.value("killed_by_request", false)) {
      state += " (by request)";
    }
    if (const auto it = robot.find("restart_pending"); it != robot.end() && it->is_string()) {
      state += ", restart pending";
      pending += fmt::format("{}: restart pending: {}\n", field(robot, "id"), cell(*it));
    }
    table.add_row(
        {field(robot, "id"), field(robot, "team"),
         robot.value("goalie", false) ? "goalie" : "player", state, field(robot, "pid"),
         field(robot, "restarts"), field(robot, "last_cycle"), field(robot, "task"),
         robot_position(robot), field(robot, "stamina"),
         robot_exit(robot.is_object() ? robot.value("exit", nlohmann::json()) : nlohmann::json())});
  }
  return table.render() + pending;
}

std::string robot_action(const nlohmann::json& robot, std::string_view action) {
  std::string out = fmt::format("{}: {} requested (state {}, pid {})\n", field(robot, "id"),
                                action, field(robot, "state"), field(robot, "pid"));
  if (const auto it = robot.find("restart_pending"); it != robot.end() && it->is_string()) {
    out += fmt::format("{}: restart pending: {}\n", field(robot, "id"), cell(*it));
  }
  return out;
}

}  // namespace hamr::cli::render
