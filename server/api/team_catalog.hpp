#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/match/match_config.hpp"

namespace hamr::server::api {

// The named teams of a teams file (hamr-manager --teams FILE): a JSON object
// from a name ("helios") to a team object as a match request takes it,
// usually an external team's command spec (docs/opponents.md). A request
// names one with {"team": "helios"}. A plain value, read once at start-up;
// thread-safe to read.
class TeamCatalog {
 public:
  TeamCatalog() = default;
  explicit TeamCatalog(std::map<std::string, match::TeamConfig> teams);

  // The team registered as `name`, or nullptr.
  [[nodiscard]] const match::TeamConfig* find(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] bool empty() const { return teams_.empty(); }

  // GET /api/v1/teams: {"items": [{"name", "team": the normalised team
  // object, "binary": argv[0] (null for hamr-agent teams), "binary_exists":
  // whether it is an executable file now}]}, by name.
  [[nodiscard]] nlohmann::json to_json() const;

  // A catalog with no team, for callers that have none.
  static const TeamCatalog& none();

 private:
  std::map<std::string, match::TeamConfig> teams_;
};

inline constexpr std::string_view kCatalogNameRule = "must be 1-40 characters of [A-Za-z0-9_.-]";

// Validates a teams document: every problem is one detail of a 400-style
// request.invalid error, named `NAME.field` (an entry's errors are a team
// object's, as a match request's side reports them). Never throws.
[[nodiscard]] tl::expected<TeamCatalog, ApiError> parse_team_catalog(
    const nlohmann::json& document);

// Reads and validates the teams file at `path`. The error is one text for a
// person at a terminal: the file and, for bad JSON, where; for a bad entry
// every field error, one per line ("teams.json: helios.argv: required").
[[nodiscard]] tl::expected<TeamCatalog, std::string> load_team_catalog(
    const std::filesystem::path& path);

// Whether `path` names an executable regular file (as exec needs it).
[[nodiscard]] bool is_executable_file(const std::string& path);

}  // namespace hamr::server::api
