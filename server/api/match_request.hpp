#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/api/team_catalog.hpp"
#include "server/match/match_config.hpp"

namespace hamr::server::api {

inline constexpr std::int64_t kMaxSeed = 2147483647;
inline constexpr int kMaxHalfTime = 3600;

// Validates a POST /matches body (every field optional, see the contract)
// into a MatchConfig with the contract's defaults filled in; `default_seed`
// is used when the body names none. Every problem found is one detail of a
// 400 request.invalid error (unknown fields included); the body must be a
// JSON object. For kind rcssserver `binary` must name an existing executable
// file, and is stored absolute (a relative one is taken from the manager's
// working directory: the server runs in its match folder); `host`/`port`
// are only for kind external (the manager leases ports otherwise); `seed`
// only for servers that take one (server_takes_seed). Server options are
// `server::NAME`/`player::NAME` keys with scalar values (kept as text: true,
// 200, 0.5); the port options are the manager's. A side is a hamr-agent
// team, an external team's command spec ({"kind": "command", ...}), or a
// named team of `teams` ({"team": "helios"}); see parse_team_object.
// Never throws.
[[nodiscard]] tl::expected<match::MatchConfig, ApiError> parse_match_request(
    const nlohmann::json& body, std::uint32_t default_seed,
    const TeamCatalog& teams = TeamCatalog::none());

// Validates one team object into `team` (which holds the defaults), every
// problem one FieldError under `prefix`:
// - hamr-agent robots (no kind, or "kind": "agents"): name, architecture,
//   players, options {formation, comm_layers, coach (boolean, default true)};
// - an external team ("kind": "command"): name, players (how many it puts
//   on the pitch, default 11), argv (non-empty strings, argv[0] an absolute
//   path), cwd (absolute), env (NAME -> string), registered_as (the teams
//   file entry it came from, informational); every string may hold the
//   placeholders of server/match/command_placeholders.hpp and no other
//   braces. The binary need not exist yet: a missing one fails the match.
// - a named team ({"team": NAME}, with optional name and players to
//   override): the entry of `teams`, an unknown NAME being an error.
void parse_team_object(const nlohmann::json& object, const std::string& prefix,
                       const TeamCatalog& teams, match::TeamConfig& team,
                       std::vector<FieldError>& errors);

// The normalised team object of `team`: what parse_team_object reads back
// to the same team (an external team inline, with its registered_as).
[[nodiscard]] nlohmann::json team_to_json(const match::TeamConfig& team);

// The normalised create body of `config`, as a match object's "config":
// every server field (host/port for external, binary for rcssserver), the
// seed, and each team's name, architecture, players and the options given.
[[nodiscard]] nlohmann::json config_to_json(const match::MatchConfig& config);

}  // namespace hamr::server::api
