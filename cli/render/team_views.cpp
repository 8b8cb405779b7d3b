#include "cli/render/team_views.hpp"

#include <fmt/format.h>

#include "cli/render/table.hpp"
#include "cli/render/text.hpp"

namespace hamr::cli::render {

std::string team_list(const nlohmann::json& list) {
  const auto items =
      list.is_object() ? list.value("items", nlohmann::json::array()) : nlohmann::json::array();
  if (!items.is_array() || items.empty()) {
    return "no named teams (start hamr-manager with --teams FILE, see docs/opponents.md)\n";
  }
  Table table({"NAME", "TEAM", "KIND", "PLAYERS", "BINARY"});
  table.align_right(3);
  for (const auto& item : items) {
    const auto team = item.value("team", nlohmann::json::object());
    const bool command = team.value("kind", "") == "command";
    std::string binary = "hamr-agent";
    if (command) {
      binary = field(item, "binary");
      if (!item.value("binary_exists", false)) {
        binary += " (missing)";
      }
    }
    table.add_row({field(item, "name"), team.contains("name") ? field(team, "name") : "-",
                   command ? "command" : team.value("architecture", "hamr"),
                   team.contains("players") ? field(team, "players") : "11", binary});
  }
  return table.render();
}

}  // namespace hamr::cli::render
