#pragma once

#include <string>
#include <string_view>
#include <variant>

#include <tl/expected.hpp>

#include "rcss/commands/card.hpp"
#include "rcss/commands/command_error.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/commands/trainer_command.hpp"

namespace hamr::rcss::commands {

// Commands a connected monitor sends (spec §9.3), parsed the way
// rcssserver's Monitor::parseCommand does. Positions are in the monitor's
// 1/16 m units as sent (divide by 16 for metres). The trainer-style commands
// (start, change_mode, move, recover, check_ball) are only honoured by
// rcssserver in coach mode; the simulator answers
// `(error illegal_command_form)` otherwise. (rcssserver compares the whole
// datagram with "change_player_type", so a monitor can never change player
// types; that command is not accepted here either.) Plain value types.

// `(dispstart)`: kick off.
struct DispStart {
  friend bool operator==(const DispStart&, const DispStart&) = default;
};

// `(dispfoul X Y SIDE)`: SIDE 1 free kick for the left team, −1 for the
// right, 0 drop ball.
struct DispFoul {
  int x = 0;
  int y = 0;
  int side = 0;
  friend bool operator==(const DispFoul&, const DispFoul&) = default;
};

// `(dispplayer SIDE UNUM X Y ANG)`: move a player, ANG in degrees.
struct DispPlayer {
  int side = 0;
  int unum = 0;
  int x = 0;
  int y = 0;
  int angle = 0;
  friend bool operator==(const DispPlayer&, const DispPlayer&) = default;
};

// `(dispdiscard SIDE UNUM)`: remove a player.
struct DispDiscard {
  int side = 0;
  int unum = 0;
  friend bool operator==(const DispDiscard&, const DispDiscard&) = default;
};

// `(dispcard SIDE UNUM yellow|red)`.
struct DispCard {
  int side = 0;
  int unum = 0;
  Card card = Card::Yellow;
  friend bool operator==(const DispCard&, const DispCard&) = default;
};

// `(dispbye)`: disconnect.
struct DispBye {
  friend bool operator==(const DispBye&, const DispBye&) = default;
};

using MonitorCommand =
    std::variant<DispStart, DispFoul, DispPlayer, DispDiscard, DispCard, DispBye, Compression,
                 Start, ChangeMode, MoveBall, MovePlayer, Recover, CheckBall>;

// Parses one monitor datagram (trailing NULs ignored). Errors carry
// rcssserver's tokens: illegal_command_form (unknown or malformed
// command), illegal_object_form (bad move object), illegal_mode.
[[nodiscard]] tl::expected<MonitorCommand, CommandError> parse_monitor_command(
    std::string_view text);

// The canonical text of `command`, e.g. `(dispfoul 160 0 1)`.
[[nodiscard]] std::string to_string(const MonitorCommand& command);

}  // namespace hamr::rcss::commands
