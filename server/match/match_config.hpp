#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamr::server::match {

// Which soccer server a match runs on.
enum class ServerKind {
  Embedded,    // hamr-sim, started by the manager on leased ports
  Rcssserver,  // the user's rcssserver binary, started on leased ports
  External,    // a server someone else runs at host:port; nothing started
};

// The robot stack a team runs (hamr-agent --arch), in the order of
// agent/architecture_names.hpp (the one list of names; match_config.cpp
// checks the two agree).
enum class Architecture { Hamr, Lma, Reactive };

// A team that is a command of its own (e.g. HELIOS base's start.sh): the
// manager runs it once for the whole side, in its own process group, and
// knows its players only from the monitor's frames. Every string may hold
// the placeholders {host} {port} {coach_port} {olcoach_port} {team}
// {log_dir} (command_team.hpp expands them); argv[0] is an absolute path.
struct TeamCommand {
  std::vector<std::string> argv;
  // Working directory; empty: the match folder.
  std::string cwd;
  // Added to (or replacing in) the manager's environment.
  std::map<std::string, std::string> env;
  // The teams file entry it came from ("helios"), empty for one written
  // into the request itself. For display only: the spec above is complete.
  std::string registered_as;
};

// One team of a match, already validated by whoever parsed it (the API):
// name 1..15 of [A-Za-z0-9_-], players 1..11. Without `command` the team is
// hamr-agent robots of `architecture`, one process per robot; with it, an
// external team whose command puts `players` players on the pitch
// (architecture, formation, comm_layers and coach do not apply).
struct TeamConfig {
  std::string name;
  Architecture architecture = Architecture::Hamr;
  int players = 11;
  // The team's formation and the LMA layers allowed to talk, both on each
  // robot's command line (--formation, --comm-layers).
  std::optional<std::string> formation;
  std::optional<std::vector<std::string>> comm_layers;
  std::optional<TeamCommand> command;
  // hamr-agent robots: the team's online coach (`hamr-agent --coach`)
  // chooses the heterogeneous player types once every robot is in, before
  // the kick-off (docs/agent.md). Off: the server assigns them.
  bool coach = true;
};

// The uniform number hamr-agent robots give their goalie (the robot started
// first, with --goalie).
inline constexpr int kAgentGoalieUnum = 1;

// The goalie's uniform number as known before the match: kAgentGoalieUnum
// for hamr-agent robots, none for an external team (its frames tell).
std::optional<int> goalie_unum(const TeamConfig& team);
// What the store and the API call an external team's stack (a match's
// side architecture, and the match list's architecture filter).
inline constexpr std::string_view kCommandStack = "command";
// What the store and the API call the team's stack: the architecture's
// name, or kCommandStack for an external team.
std::string team_stack(const TeamConfig& team);

// Everything needed to run one match. A plain value; the API normalises a
// create body into it and stores it with the match (seed included).
struct MatchConfig {
  ServerKind kind = ServerKind::Embedded;
  // rcssserver: the program to run.
  std::string binary;
  // External: where the server is. Embedded/rcssserver: ignored (127.0.0.1
  // and the leased ports).
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  bool synch_mode = true;
  // Seconds of one half (server::half_time; 10 cycles per second).
  int half_time = 300;
  // The server's seed (server_takes_seed) and the base of the robots' seeds.
  std::uint32_t seed = 1;
  // Extra server options, name -> value, e.g. {"server::audio_cut_dist","200"}.
  // Given last, so they override the runner's own choices.
  std::map<std::string, std::string> options;
  TeamConfig left{"HAMR", Architecture::Hamr, 11, std::nullopt, std::nullopt, std::nullopt};
  TeamConfig right{"Reactive", Architecture::Reactive, 11, std::nullopt, std::nullopt,
                   std::nullopt};
};

// "embedded", "rcssserver", "external".
const char* to_string(ServerKind kind);
// Whether the server of `kind` takes the match's seed: hamr-sim does
// (hamr::seed); an rcssserver binary or an external server does not, so its
// matches are not reproducible and show no seed.
bool server_takes_seed(ServerKind kind);
// "hamr", "lma", "reactive".
const char* to_string(Architecture architecture);
std::optional<ServerKind> server_kind_from_string(const std::string& text);
std::optional<Architecture> architecture_from_string(const std::string& text);

}  // namespace hamr::server::match
