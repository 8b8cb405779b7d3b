#include "server/api/match_request.hpp"

#include "agent/architecture_names.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "agent/sequencer/formation.hpp"
#include "server/api/field_reader.hpp"
#include "server/match/command_placeholders.hpp"
#include "agent/telemetry/control_message.hpp"
#include "rcss/params/path_params.hpp"

namespace hamr::server::api {
namespace {

using nlohmann::json;

constexpr std::string_view kTeamNameRule = "must be 1-15 characters of [A-Za-z0-9_-]";
// Ports are leased by the manager, so a body may not pick them.
constexpr std::array<std::string_view, 3> kManagedOptions{"server::port", "server::coach_port",
                                                          "server::olcoach_port"};

bool valid_team_name(std::string_view name) {
  if (name.empty() || name.size() > 15) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

// A host name or dotted address: letters, digits, '.', '-', at most 253.
bool valid_host(std::string_view host) {
  if (host.empty() || host.size() > 253 || host.front() == '.' || host.front() == '-') {
    return false;
  }
  return std::all_of(host.begin(), host.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '.' || c == '-';
  });
}

// `server::name` or `player::name`, name of [a-z0-9_].
bool valid_option_key(std::string_view key) {
  std::string_view name;
  if (key.starts_with("server::")) {
    name = key.substr(8);
  } else if (key.starts_with("player::")) {
    name = key.substr(8);
  } else {
    return false;
  }
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// The program `binary` names, as the runner will exec it: absolute. The
// server runs in its match folder and exec searches no PATH, so a relative
// path is taken from the manager's working directory here, where it was
// checked; "" when that directory is unknown.
std::string resolve_program(const std::string& binary) {
  std::error_code error;
  const auto absolute = std::filesystem::absolute(binary, error);
  return error ? std::string() : absolute.lexically_normal().string();
}

void parse_server(FieldReader& body, match::MatchConfig& server, std::vector<FieldError>& errors) {
  const json* object = body.object("server");
  if (object == nullptr) {
    return;
  }
  FieldReader reader(*object, "server", errors);
  reader.reject_unknown(
      {"kind", "binary", "host", "port", "synch_mode", "half_time", "seed", "options"});
  if (auto kind = reader.string("kind")) {
    if (auto parsed = match::server_kind_from_string(*kind)) {
      server.kind = *parsed;
    } else {
      reader.fail("kind", "must be one of embedded, rcssserver, external");
    }
  }
  const auto binary = reader.string("binary");
  if (server.kind == match::ServerKind::Rcssserver) {
    if (!binary) {
      if (!reader.has("binary")) {
        reader.fail("binary", "required for kind rcssserver");
      }
    } else if (const auto program = resolve_program(*binary);
               program.empty() || !is_executable_file(program)) {
      reader.fail("binary", fmt::format("{} is not an executable file", *binary));
    } else {
      server.binary = program;
    }
  } else if (binary) {
    reader.fail("binary", "only for kind rcssserver");
  }
  const auto host = reader.string("host");
  const auto port = reader.integer("port", 1, 65535);
  if (server.kind == match::ServerKind::External) {
    if (host) {
      if (valid_host(*host)) {
        server.host = *host;
      } else {
        reader.fail("host", "must be a host name or IPv4 address");
      }
    }
    if (port) {
      server.port = static_cast<std::uint16_t>(*port);
    }
  } else {
    if (host) {
      reader.fail("host", "only for kind external");
    }
    if (port) {
      reader.fail("port", "only for kind external (the manager leases ports)");
    }
  }
  if (auto synch = reader.boolean("synch_mode")) {
    server.synch_mode = *synch;
  }
  if (auto half_time = reader.integer("half_time", 1, kMaxHalfTime)) {
    server.half_time = static_cast<int>(*half_time);
  }
  if (auto seed = reader.integer("seed", 0, kMaxSeed)) {
    if (match::server_takes_seed(server.kind)) {
      server.seed = static_cast<std::uint32_t>(*seed);
    } else {
      reader.fail("seed", fmt::format("only for kind embedded: hamr-sim takes a seed, {} servers "
                                      "do not",
                                      match::to_string(server.kind)));
    }
  }
  if (const json* options = reader.object("options")) {
    for (const auto& [key, value] : options->items()) {
      const std::string field = fmt::format("options.{}", key);
      if (!valid_option_key(key)) {
        reader.fail(field, "must be server::NAME or player::NAME with NAME of [a-z0-9_]");
      } else if (std::find(kManagedOptions.begin(), kManagedOptions.end(), key) !=
                 kManagedOptions.end()) {
        reader.fail(field, "is set by the manager");
      } else if (key.starts_with("server::") &&
                 rcss::params::names_a_path(std::string_view(key).substr(8))) {
        reader.fail(field, "names a file, folder or program: the manager owns the match folder");
      } else if (!value.is_primitive() || value.is_null()) {
        reader.fail(field, fmt::format("must be a string, number or boolean, not {}",
                                       value.type_name()));
      } else if (value.is_number_float() && !std::isfinite(value.get<double>())) {
        reader.fail(field, "must be finite");
      } else {
        server.options.emplace(key, value.is_string() ? value.get<std::string>() : value.dump());
      }
    }
  }
}

// The name and players fields every kind of team object has.
void parse_name_and_players(FieldReader& reader, match::TeamConfig& team) {
  if (auto name = reader.string("name")) {
    if (valid_team_name(*name)) {
      team.name = *name;
    } else {
      reader.fail("name", std::string(kTeamNameRule));
    }
  }
  if (auto players = reader.integer("players", 1, 11)) {
    team.players = static_cast<int>(*players);
  }
}

// A string of a command spec: no braces but the placeholders'.
bool check_placeholders(FieldReader& reader, const std::string& field, const std::string& text) {
  if (const auto unknown = match::unknown_placeholder(text)) {
    reader.fail(field, fmt::format("{} is not a placeholder (use {{host}} {{port}} {{coach_port}} "
                                   "{{olcoach_port}} {{team}} {{log_dir}})",
                                   *unknown));
    return false;
  }
  return true;
}

// An environment variable's name: [A-Za-z_][A-Za-z0-9_]*.
bool valid_env_name(std::string_view name) {
  return !name.empty() && !(name.front() >= '0' && name.front() <= '9') &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                  c == '_';
         });
}

void parse_command_team(FieldReader& reader, match::TeamConfig& team) {
  reader.reject_unknown({"kind", "name", "players", "argv", "cwd", "env", "registered_as"});
  parse_name_and_players(reader, team);
  match::TeamCommand command;
  if (!reader.has("argv")) {
    reader.fail("argv", "required: the command that starts the team, e.g. "
                        "[\"/opt/helios/start.sh\", \"-h\", \"{host}\", \"-p\", \"{port}\", "
                        "\"-t\", \"{team}\"]");
  } else if (const json* argv = reader.array("argv")) {
    bool ok = !argv->empty();
    for (std::size_t i = 0; i < argv->size(); ++i) {
      const json& arg = (*argv)[i];
      const std::string field = fmt::format("argv[{}]", i);
      if (!arg.is_string()) {
        reader.fail(field, fmt::format("must be a string, not {}", arg.type_name()));
        ok = false;
        continue;
      }
      ok = check_placeholders(reader, field, arg.get<std::string>()) && ok;
      command.argv.push_back(arg.get<std::string>());
    }
    if (argv->empty()) {
      reader.fail("argv", "must name the program at least");
    } else if (ok && !command.argv.front().starts_with("/")) {
      reader.fail("argv[0]",
                  "must be an absolute path (the command runs in the match folder and no PATH "
                  "is searched)");
      ok = false;
    }
    if (!ok) {
      command.argv.clear();
    }
  }
  if (auto cwd = reader.string("cwd")) {
    if (check_placeholders(reader, "cwd", *cwd)) {
      if (cwd->starts_with("/") || cwd->starts_with("{log_dir}")) {
        command.cwd = *cwd;
      } else {
        reader.fail("cwd", "must be an absolute path");
      }
    }
  }
  if (const json* env = reader.object("env")) {
    for (const auto& [name, value] : env->items()) {
      const std::string field = fmt::format("env.{}", name);
      if (!valid_env_name(name)) {
        reader.fail(field, "must be a name of [A-Za-z0-9_] not starting with a digit");
      } else if (!value.is_string()) {
        reader.fail(field, fmt::format("must be a string, not {}", value.type_name()));
      } else if (check_placeholders(reader, field, value.get<std::string>())) {
        command.env.emplace(name, value.get<std::string>());
      }
    }
  }
  if (auto registered = reader.string("registered_as")) {
    command.registered_as = *registered;
  }
  team.command = std::move(command);
  team.formation.reset();
  team.comm_layers.reset();
}

// {"team": NAME, "name"?, "players"?}: the catalog's entry.
void parse_named_team(FieldReader& reader, const TeamCatalog& teams, match::TeamConfig& team) {
  reader.reject_unknown({"team", "name", "players"});
  const auto name = reader.string("team");
  if (!name) {
    return;
  }
  const match::TeamConfig* registered = teams.find(*name);
  if (registered == nullptr) {
    const auto known = teams.names();
    std::string list;
    for (const auto& one : known) {
      list += (list.empty() ? "" : ", ") + one;
    }
    reader.fail("team", known.empty()
                            ? fmt::format("no team {} (the manager was started without --teams)",
                                          *name)
                            : fmt::format("no team {} in the teams file (it has {})", *name, list));
    return;
  }
  team = *registered;
  if (team.command && team.command->registered_as.empty()) {
    team.command->registered_as = *name;
  }
  parse_name_and_players(reader, team);
}

void parse_agent_team(FieldReader& reader, match::TeamConfig& team,
                      std::vector<FieldError>& errors) {
  reader.reject_unknown({"kind", "name", "architecture", "players", "options"});
  parse_name_and_players(reader, team);
  team.command.reset();
  if (auto architecture = reader.string("architecture")) {
    if (auto parsed = match::architecture_from_string(*architecture)) {
      team.architecture = *parsed;
    } else {
      reader.fail("architecture", "must be one of " + architectures::joined_names());
    }
  }
  const json* options = reader.object("options");
  if (options == nullptr) {
    return;
  }
  FieldReader option_reader(*options, reader.path("options"), errors);
  option_reader.reject_unknown({"formation", "comm_layers", "coach"});
  if (auto coach = option_reader.boolean("coach")) {
    team.coach = *coach;
  }
  if (auto formation = option_reader.string("formation")) {
    if (agent::sequencer::formation_from_string(*formation)) {
      team.formation = *formation;
    } else {
      option_reader.fail("formation",
                         "must be one of 4-2-4, 4-4-2, 4-3-3, 3-3-4, 2-4-4, kickoff");
    }
  }
  if (const json* layers = option_reader.array("comm_layers")) {
    std::vector<std::string> names;
    bool ok = true;
    for (const auto& layer : *layers) {
      const auto& known = agent::telemetry::kLayers;
      if (!layer.is_string() ||
          std::find(std::begin(known), std::end(known), layer.get<std::string>()) ==
              std::end(known)) {
        ok = false;
        continue;
      }
      if (std::find(names.begin(), names.end(), layer.get<std::string>()) == names.end()) {
        names.push_back(layer.get<std::string>());
      }
    }
    if (ok) {
      team.comm_layers = std::move(names);
    } else {
      option_reader.fail("comm_layers",
                         "must list layers of controller, sequencer, deliberator, coordinator");
    }
  }
}

}  // namespace

void parse_team_object(const json& object, const std::string& prefix, const TeamCatalog& teams,
                       match::TeamConfig& team, std::vector<FieldError>& errors) {
  if (!object.is_object()) {
    errors.push_back({prefix, fmt::format("must be an object, not {}", object.type_name())});
    return;
  }
  FieldReader reader(object, prefix, errors);
  if (reader.has("team")) {
    parse_named_team(reader, teams, team);
    return;
  }
  const auto kind = reader.string("kind");
  if (kind && *kind == "command") {
    parse_command_team(reader, team);
  } else if (!kind || *kind == "agents") {
    parse_agent_team(reader, team, errors);
  } else {
    reader.fail("kind", "must be agents (hamr-agent robots) or command (an external team)");
  }
}

json team_to_json(const match::TeamConfig& team) {
  if (team.command) {
    json env = json::object();
    for (const auto& [name, value] : team.command->env) {
      env[name] = value;
    }
    json object = {{"kind", "command"},
                   {"name", team.name},
                   {"players", team.players},
                   {"argv", team.command->argv},
                   {"env", std::move(env)}};
    if (!team.command->cwd.empty()) {
      object["cwd"] = team.command->cwd;
    }
    if (!team.command->registered_as.empty()) {
      object["registered_as"] = team.command->registered_as;
    }
    return object;
  }
  json options = json::object();
  if (team.formation) {
    options["formation"] = *team.formation;
  }
  if (team.comm_layers) {
    options["comm_layers"] = *team.comm_layers;
  }
  if (!team.coach) {
    options["coach"] = false;
  }
  return {{"name", team.name},
          {"architecture", match::to_string(team.architecture)},
          {"players", team.players},
          {"options", std::move(options)}};
}

json config_to_json(const match::MatchConfig& config) {
  json options = json::object();
  for (const auto& [key, value] : config.options) {
    options[key] = value;
  }
  json server = {{"kind", match::to_string(config.kind)},
                 {"synch_mode", config.synch_mode},
                 {"half_time", config.half_time},
                 {"options", std::move(options)}};
  if (match::server_takes_seed(config.kind)) {
    server["seed"] = config.seed;
  }
  if (config.kind == match::ServerKind::Rcssserver) {
    server["binary"] = config.binary;
  }
  if (config.kind == match::ServerKind::External) {
    server["host"] = config.host;
    server["port"] = config.port;
  }
  return {{"server", std::move(server)},
          {"left", team_to_json(config.left)},
          {"right", team_to_json(config.right)}};
}

tl::expected<match::MatchConfig, ApiError> parse_match_request(const json& body,
                                                               std::uint32_t default_seed,
                                                               const TeamCatalog& teams) {
  if (!body.is_object()) {
    return tl::make_unexpected(
        ApiError::invalid({{"body", fmt::format("must be an object, not {}", body.type_name())}}));
  }
  std::vector<FieldError> errors;
  FieldReader reader(body, "", errors);
  reader.reject_unknown({"server", "left", "right"});
  match::MatchConfig request;
  request.seed = default_seed;
  parse_server(reader, request, errors);
  const std::array<std::pair<const char*, match::TeamConfig*>, 2> sides{
      {{"left", &request.left}, {"right", &request.right}}};
  for (const auto& [side, team] : sides) {
    if (const json* object = reader.object(side)) {
      parse_team_object(*object, side, teams, *team, errors);
    }
  }
  if (request.left.name == request.right.name) {
    errors.push_back({"right.name", "must differ from left.name"});
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return request;
}

}  // namespace hamr::server::api
