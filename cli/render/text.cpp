#include "cli/render/text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <ctime>

namespace hamr::cli::render {
namespace {

std::optional<long> parse_timestamp(const nlohmann::json& value) {
  if (!value.is_string()) {
    return std::nullopt;
  }
  const auto text = value.get<std::string>();
  std::tm tm{};
  char zone = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &zone) != 7 ||
      zone != 'Z') {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<long>(timegm(&tm));
}

}  // namespace

std::string cell(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return "-";
    case nlohmann::json::value_t::string:
      return value.get<std::string>();
    case nlohmann::json::value_t::boolean:
      return value.get<bool>() ? "yes" : "no";
    case nlohmann::json::value_t::number_float:
      return fmt::format("{:.1f}", value.get<double>());
    case nlohmann::json::value_t::array: {
      std::string out;
      for (const auto& item : value) {
        out += (out.empty() ? "" : ",") + cell(item);
      }
      return out.empty() ? "-" : out;
    }
    case nlohmann::json::value_t::object: {
      std::string out;
      for (const auto& [key, item] : value.items()) {
        out += (out.empty() ? "" : " ") + key + "=" + cell(item);
      }
      return out.empty() ? "-" : out;
    }
    default:
      return value.dump();
  }
}

std::string field(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) {
    return "-";
  }
  const auto it = object.find(key);
  return it == object.end() ? "-" : cell(*it);
}

std::string cycle_clock(const nlohmann::json& cycle) {
  if (!cycle.is_number_integer()) {
    return cell(cycle);
  }
  const auto cycles = cycle.get<long>();
  const long seconds = cycles / 10;
  return fmt::format("{} ({}:{:02})", cycles, seconds / 60, seconds % 60);
}

std::string timestamp(const nlohmann::json& value) {
  if (!parse_timestamp(value)) {
    return cell(value);
  }
  auto text = value.get<std::string>();
  text[10] = ' ';
  text.pop_back();
  return text + " UTC";
}

std::optional<long> seconds_between(const nlohmann::json& from, const nlohmann::json& to) {
  const auto a = parse_timestamp(from);
  const auto b = parse_timestamp(to);
  if (!a || !b) {
    return std::nullopt;
  }
  return *b - *a;
}

std::string duration(long seconds) {
  if (seconds < 60) {
    return fmt::format("{}s", seconds);
  }
  if (seconds < 3600) {
    return fmt::format("{}m {:02}s", seconds / 60, seconds % 60);
  }
  return fmt::format("{}h {:02}m {:02}s", seconds / 3600, seconds / 60 % 60, seconds % 60);
}

std::string team(const nlohmann::json& side) {
  const std::string name = field(side, "name");
  const std::string architecture = field(side, "architecture");
  return architecture == "-" ? name : fmt::format("{} ({})", name, architecture);
}

std::string page_footer(const nlohmann::json& list) {
  const auto total = list.value("total", 0L);
  const auto offset = list.value("offset", 0L);
  const auto shown = list.contains("items") && list["items"].is_array()
                         ? static_cast<long>(list["items"].size())
                         : 0L;
  if (shown == 0 || (offset == 0 && shown >= total)) {
    return "";
  }
  const long last = offset + shown;
  if (last >= total) {
    return fmt::format("rows {}-{} of {}\n", offset + 1, last, total);
  }
  return fmt::format("rows {}-{} of {} (--offset {} for more)\n", offset + 1, last, total, last);
}

std::string key_values(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t width = 0;
  for (const auto& row : rows) {
    width = std::max(width, row.first.size());
  }
  std::string out;
  for (const auto& [key, value] : rows) {
    out += fmt::format("{:<{}}  {}\n", key, width, value);
  }
  return out;
}

}  // namespace hamr::cli::render
