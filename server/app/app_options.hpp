#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "server/api/team_catalog.hpp"

namespace hamr::server::app {

// hamr-manager's command line (the contract's options), parsed and with
// the defaults resolved: programs and the web root default to the build
// tree's (compile definitions) when those exist, else to files next to the
// running binary; the data dir defaults to <db dir>/hamr-data. Every path
// is absolute (match processes run in their match's folder), and the sim and
// agent are checked to be executable programs.
struct AppOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;
  std::string db_path = "hamr.db";
  std::filesystem::path web_root;
  std::optional<std::filesystem::path> token_file;
  // Writes a new token over the token file before serving (--rotate-token).
  bool rotate_token = false;
  // Host names, besides the listen address, that requests and pages may use
  // (--allowed-host NAME or NAME:PORT, repeatable; net::HostPolicy).
  std::vector<std::string> allowed_hosts;
  std::filesystem::path data_dir;
  std::filesystem::path sim_path;
  std::filesystem::path agent_path;
  std::filesystem::path loopback_bind;
  std::uint16_t port_base = 6000;
  int port_blocks = 32;
  std::size_t threads = 2;
  // Retention (--keep-matches N, --keep-days D; ManagerOptions).
  std::optional<int> keep_matches;
  std::optional<int> keep_days;
  // The named teams of --teams FILE (docs/opponents.md).
  api::TeamCatalog teams;
};

// What parsing decided when it did not produce options: the exit code
// (0 after --help, 2 for a bad option) — the message is already printed.
struct ExitRequest {
  int code = 0;
};

// Parses argv. Never throws.
[[nodiscard]] tl::expected<AppOptions, ExitRequest> parse_app_options(int argc, char** argv);

// Splits "HOST:PORT" ("[::1]:8080" for IPv6); nullopt when malformed.
[[nodiscard]] std::optional<std::pair<std::string, std::uint16_t>> parse_listen(
    const std::string& text);

// The simulator and agent programs a manager starts: `sim` and `agent`
// made absolute, or when empty the defaults (the build tree's, else next to
// the running binary); the error names the flag (--sim, --agent) of one
// that is not an executable program.
struct Programs {
  std::filesystem::path sim;
  std::filesystem::path agent;
  // libhamr-loopback-bind.so, preloaded into rcssserver (the build tree's,
  // else next to the binary); checked only when an rcssserver match starts.
  std::filesystem::path loopback_bind;
};
[[nodiscard]] tl::expected<Programs, std::string> resolve_programs(const std::string& sim,
                                                                   const std::string& agent);

// The teams of `--teams FILE` as hamr-manager and run-shard read them: an
// empty catalog when `file` is empty; a bad file prints "--teams: <why>" and
// asks for exit 2.
[[nodiscard]] tl::expected<api::TeamCatalog, ExitRequest> read_teams_option(
    const std::string& file);

// The directory holding the database file ("." for a bare name or :memory:).
[[nodiscard]] std::filesystem::path db_directory(const std::string& db_path);

}  // namespace hamr::server::app
