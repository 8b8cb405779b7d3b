#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <tl/expected.hpp>

#include "rcss/commands/command_error.hpp"

namespace hamr::rcss::commands {

// The first datagrams clients send to the simulator's well-known ports
// (spec §1.2, §8.1, §8.2, §9.1), parsed the way rcssserver's Stadium does.
// Validity that needs match state (version supported, team full, second
// goalie, reconnect during play_on…) is left to the simulator. Plain values.

// Team names: 1–15 characters of letters, digits, `+`, `-`, `_` (§0.3).
inline constexpr std::size_t kMaxTeamNameLength = 15;

// True when `name` is a valid team name.
[[nodiscard]] bool is_valid_team_name(std::string_view name);

// `(init TEAM [(version V)] [(goalie)])`, options in any order. `version`
// is the real the client sent (3 without the option); rcssserver truncates
// it to select the protocol.
struct PlayerInit {
  std::string team;
  double version = 3.0;
  bool goalie = false;
  friend bool operator==(const PlayerInit&, const PlayerInit&) = default;
};

// `(reconnect TEAM UNUM)`.
struct PlayerReconnect {
  std::string team;
  int unum = 0;
  friend bool operator==(const PlayerReconnect&, const PlayerReconnect&) = default;
};

// `(dispinit)` (version 1) or `(dispinit version N)`; negative N asks for
// JSON.
struct MonitorInit {
  double version = 1.0;
  friend bool operator==(const MonitorInit&, const MonitorInit&) = default;
};

// What may arrive first on the player port (6000).
using PlayerPortInit = std::variant<PlayerInit, PlayerReconnect, MonitorInit>;

// Parses a new client's first datagram on the player port. A trailing
// newline and trailing NULs are ignored. Errors carry rcssserver's tokens:
// illegal_teamname (no parsable name), illegal_teamname_or_too_long_teamname
// (bad character or more than 15), illegal_command_form (bad option or
// reconnect form), unknown_command (neither init, reconnect nor dispinit).
[[nodiscard]] tl::expected<PlayerPortInit, CommandError> parse_player_port_init(
    std::string_view text);

// `(init [(version V)])` on the trainer port; version 3 without the option.
struct TrainerInit {
  double version = 3.0;
  friend bool operator==(const TrainerInit&, const TrainerInit&) = default;
};

// Parses a new trainer's first datagram. Returns nothing (no error) when the
// datagram is another command: rcssserver then kicks off and executes it as
// a trainer command. Errors: illegal_command_form (no command name, a bad
// version, or a version below 1).
[[nodiscard]] tl::expected<std::optional<TrainerInit>, CommandError> parse_trainer_init(
    std::string_view text);

// `(init TEAM [COACHNAME] [(version V)])` on the online coach port; version 5
// without the option. `coach_name` is empty when absent.
struct OnlineCoachInit {
  std::string team;
  std::string coach_name;
  double version = 5.0;
  friend bool operator==(const OnlineCoachInit&, const OnlineCoachInit&) = default;
};

// Parses a new online coach's first datagram. Errors: illegal_command_form
// (not an init, no team name, bad version form),
// illegal_coachname_or_too_long_coachname, illegal_client_version
// (version below 5 or junk after it).
[[nodiscard]] tl::expected<OnlineCoachInit, CommandError> parse_online_coach_init(
    std::string_view text);

}  // namespace hamr::rcss::commands
