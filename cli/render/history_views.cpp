#include "cli/render/history_views.hpp"

#include <fmt/format.h>

#include <utility>
#include <vector>

#include "cli/render/table.hpp"
#include "cli/render/text.hpp"

namespace hamr::cli::render {
namespace {

struct Column {
  const char* header;
  const char* key;
  bool right;
};

std::vector<Column> columns_of(std::string_view kind) {
  if (kind == "events") {
    return {{"CYCLE", "cycle", true},
            {"ROBOT", "robot", false},
            {"KIND", "kind", false},
            {"DATA", "data", false}};
  }
  if (kind == "utilities") {
    return {{"CYCLE", "cycle", true},   {"ROBOT", "robot", false},    {"WHAT", "what", false},
            {"TARGET", "target", true}, {"UTILITY", "utility", true}, {"WIRE", "wire", true}};
  }
  if (kind == "bids") {
    return {{"CYCLE", "cycle", true},   {"ROBOT", "robot", false},    {"TASK", "task", true},
            {"BIDDER", "bidder", true}, {"UTILITY", "utility", true}, {"OWN", "own", false}};
  }
  if (kind == "awards") {
    return {{"CYCLE", "cycle", true},
            {"ROBOT", "robot", false},
            {"TASK", "task", true},
            {"ASSIGNEES", "assignees", false},
            {"REASSIGNED", "reassigned", false},
            {"SELF", "self", false}};
  }
  if (kind == "messages") {
    return {{"CYCLE", "cycle", true},  {"ROBOT", "robot", false}, {"DIRECTION", "direction", false},
            {"LAYER", "layer", false}, {"KIND", "kind", false},   {"FROM", "from", true},
            {"TEXT", "text", false}};
  }
  return {};
}

}  // namespace

std::string history(std::string_view kind, const nlohmann::json& list) {
  const auto items =
      list.is_object() ? list.value("items", nlohmann::json::array()) : nlohmann::json::array();
  if (!items.is_array() || items.empty()) {
    const auto offset = list.is_object() ? list.value("offset", 0L) : 0L;
    if (offset > 0) {
      return fmt::format("no {} at offset {} (total {})\n", kind, offset, list.value("total", 0L));
    }
    return fmt::format("no {}\n", kind);
  }
  const auto columns = columns_of(kind);
  if (columns.empty()) {
    std::string out;
    for (const auto& item : items) {
      out += item.dump() + "\n";
    }
    return out + page_footer(list);
  }
  std::vector<std::string> headers;
  for (const auto& column : columns) {
    headers.emplace_back(column.header);
  }
  Table table(std::move(headers));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].right) {
      table.align_right(c);
    }
  }
  for (const auto& item : items) {
    std::vector<std::string> row;
    for (const auto& column : columns) {
      row.push_back(field(item, column.key));
    }
    table.add_row(std::move(row));
  }
  return table.render() + page_footer(list);
}

}  // namespace hamr::cli::render
