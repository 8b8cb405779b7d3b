#include "server/api/team_catalog.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "server/api/match_request.hpp"

namespace hamr::server::api {

using nlohmann::json;

namespace {

bool valid_catalog_name(std::string_view name) {
  if (name.empty() || name.size() > 40) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '.' || c == '-';
  });
}

}  // namespace

bool is_executable_file(const std::string& path) {
  struct stat info {};
  // access() alone says yes to root for files without any execute bit.
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         (info.st_mode & (S_IXUSR | S_IXGRP | S_IXOTH)) != 0 && ::access(path.c_str(), X_OK) == 0;
}

TeamCatalog::TeamCatalog(std::map<std::string, match::TeamConfig> teams)
    : teams_(std::move(teams)) {}

const TeamCatalog& TeamCatalog::none() {
  static const TeamCatalog empty;
  return empty;
}

const match::TeamConfig* TeamCatalog::find(std::string_view name) const {
  const auto found = teams_.find(std::string(name));
  return found == teams_.end() ? nullptr : &found->second;
}

std::vector<std::string> TeamCatalog::names() const {
  std::vector<std::string> names;
  for (const auto& [name, team] : teams_) {
    names.push_back(name);
  }
  return names;
}

json TeamCatalog::to_json() const {
  json items = json::array();
  for (const auto& [name, team] : teams_) {
    json item = {{"name", name}, {"team", team_to_json(team)}};
    if (team.command && !team.command->argv.empty()) {
      const std::string& binary = team.command->argv.front();
      item["binary"] = binary;
      item["binary_exists"] = is_executable_file(binary);
    } else {
      // hamr-agent robots: the manager's own binary.
      item["binary"] = nullptr;
      item["binary_exists"] = true;
    }
    items.push_back(std::move(item));
  }
  return {{"items", std::move(items)}};
}

tl::expected<TeamCatalog, ApiError> parse_team_catalog(const json& document) {
  if (!document.is_object()) {
    return tl::make_unexpected(ApiError::invalid(
        {{"teams", fmt::format("must be an object from team name to team spec, not {}",
                               document.type_name())}}));
  }
  std::vector<FieldError> errors;
  std::map<std::string, match::TeamConfig> teams;
  for (const auto& [name, spec] : document.items()) {
    if (!valid_catalog_name(name)) {
      errors.push_back({name, std::string(kCatalogNameRule)});
      continue;
    }
    if (spec.is_object() && spec.contains("team")) {
      errors.push_back({name + ".team", "a teams file entry is a spec, not another name"});
      continue;
    }
    // The team name defaults to the entry's when that is one.
    match::TeamConfig team;
    const bool name_fits = name.size() <= 15 && name.find('.') == std::string::npos;
    if (name_fits) {
      team.name = name;
    } else if (spec.is_object() && !spec.contains("name")) {
      errors.push_back({name + ".name", "required: the entry's name is no team name (at most 15 "
                                        "characters of [A-Za-z0-9_-])"});
    }
    const std::size_t before = errors.size();
    parse_team_object(spec, name, TeamCatalog::none(), team, errors);
    if (team.command && team.command->argv.empty() && errors.size() == before) {
      errors.push_back({name + ".argv", "required"});
    }
    if (team.command) {
      team.command->registered_as = name;
    }
    teams.emplace(name, std::move(team));
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return TeamCatalog(std::move(teams));
}

tl::expected<TeamCatalog, std::string> load_team_catalog(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    return tl::make_unexpected(fmt::format("{}: cannot be read", path.string()));
  }
  std::stringstream text;
  text << in.rdbuf();
  json document;
  try {
    document = json::parse(text.str());
  } catch (const json::parse_error& error) {
    // nlohmann's message names the byte; a person wants the line.
    const std::string content = text.str();
    const auto upto = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, content.size());
    const auto line = 1 + std::count(content.begin(), content.begin() + upto, '\n');
    return tl::make_unexpected(
        fmt::format("{}: not JSON (line {}): {}", path.string(), line, error.what()));
  }
  auto catalog = parse_team_catalog(document);
  if (!catalog) {
    std::string message;
    for (const auto& detail : catalog.error().details) {
      message += fmt::format("{}{}: {}: {}", message.empty() ? "" : "\n", path.string(),
                             detail.field, detail.message);
    }
    return tl::make_unexpected(message);
  }
  return std::move(*catalog);
}

}  // namespace hamr::server::api
