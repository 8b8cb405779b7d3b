#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <tl/expected.hpp>

#include "rcss/commands/command_error.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/play_mode.hpp"

namespace hamr::rcss::commands {

// Commands of the trainer (offline coach, port 6001, spec §8.1), parsed the
// way rcssserver's Coach::parse_command does; the monitor's coach-mode
// commands reuse some of them. Checks that need match state (team exists,
// player type in range…) are left to the simulator. Plain value types.

// `(start)`: kick off.
struct Start {
  friend bool operator==(const Start&, const Start&) = default;
};

// `(change_mode MODE)` with a known play-mode name (never PlayMode::Null).
struct ChangeMode {
  PlayMode mode = PlayMode::BeforeKickOff;
  friend bool operator==(const ChangeMode&, const ChangeMode&) = default;
};

// `(move (ball) X Y)`, `(move (ball) X Y DIR)` (DIR ignored) or
// `(move (ball) X Y DIR VX VY)`; global coordinates. `direction` keeps the
// ignored DIR so the text can be reproduced.
struct MoveBall {
  double x = 0.0;
  double y = 0.0;
  std::optional<double> direction;
  std::optional<double> vx;  // set together with vy
  std::optional<double> vy;
  friend bool operator==(const MoveBall&, const MoveBall&) = default;
};

// `(move (player TEAM UNUM) X Y [DIR [VX VY]])`; global coordinates, DIR in
// degrees; UNUM is 1…11.
struct MovePlayer {
  std::string team;
  int unum = 0;
  double x = 0.0;
  double y = 0.0;
  std::optional<double> direction;
  std::optional<double> vx;  // set together with vy, only with direction
  std::optional<double> vy;
  friend bool operator==(const MovePlayer&, const MovePlayer&) = default;
};

// `(look)`: one `(ok look …)` with the global state.
struct Look {
  friend bool operator==(const Look&, const Look&) = default;
};

// `(eye on|off)`: switch periodic see_global messages.
struct Eye {
  bool on = false;
  friend bool operator==(const Eye&, const Eye&) = default;
};

// `(ear on|off)` from the trainer.
struct TrainerEar {
  bool on = false;
  friend bool operator==(const TrainerEar&, const TrainerEar&) = default;
};

// `(team_names)`.
struct TeamNames {
  friend bool operator==(const TeamNames&, const TeamNames&) = default;
};

// `(check_ball)`.
struct CheckBall {
  friend bool operator==(const CheckBall&, const CheckBall&) = default;
};

// `(recover)`: restore stamina etc. of all players.
struct Recover {
  friend bool operator==(const Recover&, const Recover&) = default;
};

// `(say MSG)` from the trainer: rcssserver reads the unquoted text in
// `[-0-9a-zA-Z ().+*/?<>_]` up to the last `)`. `message` is not truncated
// to freeform_msg_size here.
struct TrainerSay {
  std::string message;
  friend bool operator==(const TrainerSay&, const TrainerSay&) = default;
};

// `(change_player_type TEAM UNUM TYPE)`.
struct TrainerChangePlayerType {
  std::string team;
  int unum = 0;
  int type = 0;
  friend bool operator==(const TrainerChangePlayerType&,
                         const TrainerChangePlayerType&) = default;
};

// `(disconnect_player TEAM UNUM)`: the HFO extension that removes a player.
struct DisconnectPlayer {
  std::string team;
  int unum = 0;
  friend bool operator==(const DisconnectPlayer&, const DisconnectPlayer&) = default;
};

using TrainerCommand =
    std::variant<Start, ChangeMode, MoveBall, MovePlayer, Look, Eye, TrainerEar, TeamNames,
                 CheckBall, Recover, TrainerSay, TrainerChangePlayerType, DisconnectPlayer, Done,
                 Compression>;

// Parses one trainer datagram (trailing NULs ignored). Errors carry
// rcssserver's tokens: illegal_command_form (no command name or bad
// arguments, e.g. a ball move with five numbers or a compression level above
// 9), illegal_object_form (move of something that is neither `(ball)` nor
// `(player TEAM UNUM)` with UNUM 1…11), illegal_mode (unknown play mode),
// unknown_command.
[[nodiscard]] tl::expected<TrainerCommand, CommandError> parse_trainer_command(
    std::string_view text);

// The canonical text of `command`, e.g. `(move (player TeamA 1) -10 0 90)`.
[[nodiscard]] std::string to_string(const TrainerCommand& command);

// The move of a trainer or coach-mode monitor: `(move (ball) …)` or
// `(move (player TEAM UNUM) …)`.
using TrainerMove = std::variant<MoveBall, MovePlayer>;

// Reads a `(move …)` datagram as rcssserver's Coach::parse_move does
// (`" ( move ( %127[^)] ) %lf %lf %lf %lf %lf )"`: up to five numbers, junk
// after them ignored). Errors: illegal_object_form (fewer than two numbers,
// unknown object, UNUM outside 1…11), illegal_command_form (five numbers).
[[nodiscard]] tl::expected<TrainerMove, CommandError> parse_trainer_move(std::string_view text);

// Reads a `(change_mode MODE)` datagram. Errors: illegal_command_form,
// illegal_mode.
[[nodiscard]] tl::expected<ChangeMode, CommandError> parse_change_mode(std::string_view text);

}  // namespace hamr::rcss::commands
