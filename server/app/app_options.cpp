#include "server/app/app_options.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <system_error>

#include "server/net/host_policy.hpp"

namespace hamr::server::app {
namespace {

std::filesystem::path self_directory() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path(error) : exe.parent_path();
}

// The build-tree default when it exists, else `name` next to the binary.
std::filesystem::path default_path(const char* build_tree, const char* name) {
  std::error_code error;
  if (std::filesystem::exists(build_tree, error)) {
    return build_tree;
  }
  return self_directory() / name;
}

// `path` made absolute against the manager's working directory: match
// processes run in their match's folder, where a relative path means
// something else.
std::filesystem::path absolute_path(const std::filesystem::path& path) {
  std::error_code error;
  auto result = std::filesystem::absolute(path, error);
  return error ? path : result.lexically_normal();
}

// Whether `path` names a program the manager can start.
bool is_executable(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::optional<std::pair<std::string, std::uint16_t>> parse_listen(const std::string& text) {
  std::string host;
  std::string port;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find("]:");
    if (close == std::string::npos) {
      return std::nullopt;
    }
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos) {
      return std::nullopt;
    }
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  unsigned value = 0;
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (host.empty() || port.empty() || error != std::errc() || end != port.data() + port.size() ||
      value > 65535) {
    return std::nullopt;
  }
  return std::pair{host, static_cast<std::uint16_t>(value)};
}

std::filesystem::path db_directory(const std::string& db_path) {
  if (db_path == ":memory:") {
    return ".";
  }
  const auto parent = std::filesystem::path(db_path).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

tl::expected<AppOptions, ExitRequest> parse_app_options(int argc, char** argv) {
  AppOptions options;
  CLI::App cli{"hamr-manager: runs HAMR robot teams and serves the REST/WebSocket API"};
  std::string listen = "127.0.0.1:8080";
  std::string web_root;
  std::string token_file;
  std::string data_dir;
  std::string sim;
  std::string agent;
  std::string teams_file;
  cli.add_option("--listen", listen, "HOST:PORT to serve HTTP on (port 0: any free port)")
      ->capture_default_str();
  cli.add_option("--db", options.db_path, "SQLite database file")->capture_default_str();
  cli.add_option("--web-root", web_root, "directory of the web console");
  cli.add_option("--token-file", token_file, "file holding the API token");
  cli.add_flag("--rotate-token", options.rotate_token,
               "write a new API token over the token file before serving (the old one stops "
               "working)");
  cli.add_option("--allowed-host", options.allowed_hosts,
                 "a name clients may reach the manager by, besides the listen address: NAME (on "
                 "the listen port) or NAME:PORT; repeatable")
      ->allow_extra_args(false);
  cli.add_option("--data-dir", data_dir, "match files (default <db dir>/hamr-data)");
  cli.add_option("--sim", sim, "hamr-sim binary");
  cli.add_option("--agent", agent, "hamr-agent binary");
  cli.add_option("--teams", teams_file,
                 "JSON file of named teams (name -> team spec, e.g. an external team's command) "
                 "that matches and experiments may name; see docs/opponents.md");
  cli.add_option("--port-base", options.port_base, "first UDP port leased to matches")
      ->capture_default_str();
  cli.add_option("--port-blocks", options.port_blocks, "blocks of three UDP ports to lease")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cli.add_option("--threads", options.threads, "HTTP io threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cli.add_option("--keep-matches", options.keep_matches,
                 "keep only the newest N matches that are over; older ones are deleted at "
                 "start-up and daily")
      ->check(CLI::Range(1, 1000000));
  cli.add_option("--keep-days", options.keep_days,
                 "delete matches that ended more than D days ago, at start-up and daily")
      ->check(CLI::Range(1, 36500));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return tl::make_unexpected(ExitRequest{cli.exit(error)});
  }
  auto teams = read_teams_option(teams_file);
  if (!teams) {
    return tl::make_unexpected(teams.error());
  }
  options.teams = std::move(*teams);
  const auto endpoint = parse_listen(listen);
  if (!endpoint) {
    std::fprintf(stderr, "--listen: expected HOST:PORT, got %s\n", listen.c_str());
    return tl::make_unexpected(ExitRequest{2});
  }
  if (auto policy = net::HostPolicy::make(options.allowed_hosts); !policy) {
    std::fprintf(stderr, "--allowed-host: %s\n", policy.error().c_str());
    return tl::make_unexpected(ExitRequest{2});
  }
  options.host = endpoint->first;
  options.port = endpoint->second;
  options.web_root = web_root.empty() ? default_path(HAMR_DEFAULT_WEB_ROOT, "web") : std::filesystem::path(web_root);
  if (!token_file.empty()) {
    options.token_file = token_file;
  }
  options.data_dir = data_dir.empty() ? db_directory(options.db_path) / "hamr-data" : std::filesystem::path(data_dir);
  options.web_root = absolute_path(options.web_root);
  options.data_dir = absolute_path(options.data_dir);
  auto programs = resolve_programs(sim, agent);
  if (!programs) {
    std::fprintf(stderr, "%s\n", programs.error().c_str());
    return tl::make_unexpected(ExitRequest{2});
  }
  options.sim_path = programs->sim;
  options.agent_path = programs->agent;
  options.loopback_bind = programs->loopback_bind;
  return options;
}

tl::expected<api::TeamCatalog, ExitRequest> read_teams_option(const std::string& file) {
  if (file.empty()) {
    return api::TeamCatalog{};
  }
  auto teams = api::load_team_catalog(file);
  if (!teams) {
    std::fprintf(stderr, "--teams: %s\n", teams.error().c_str());
    return tl::make_unexpected(ExitRequest{2});
  }
  return std::move(*teams);
}

tl::expected<Programs, std::string> resolve_programs(const std::string& sim,
                                                     const std::string& agent) {
  Programs programs{
      absolute_path(sim.empty() ? default_path(HAMR_DEFAULT_SIM, "hamr-sim") : std::filesystem::path(sim)),
      absolute_path(agent.empty() ? default_path(HAMR_DEFAULT_AGENT, "hamr-agent") : std::filesystem::path(agent)),
      absolute_path(default_path(HAMR_DEFAULT_LOOPBACK_BIND, "libhamr-loopback-bind.so"))};
  for (const auto& [flag, path] : {std::pair{"--sim", programs.sim}, std::pair{"--agent", programs.agent}}) {
    if (!is_executable(path)) {
      return tl::make_unexpected(std::string(flag) + ": " + path.string() + " is not an executable program");
    }
  }
  return programs;
}

}  // namespace hamr::server::app
