#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/commands/command_error.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/commands/trainer_command.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::commands {

// Commands of an online coach (port 6002, spec §8.2), parsed the way
// rcssserver's OnlineCoach::parse_command does. The coach language message
// of `say` is kept as its S-expression; limits that need match state
// (play_on windows, message counts, substitutions) are left to the
// simulator. Plain value types.

// `(say CLANG)`, v7+: `message` is the CLANG expression, e.g.
// `(freeform "hi all")`, `(info …)`, `(advice …)`, `(define …)`, `(meta …)`,
// `(rule …)`, `(delete …)`.
struct CoachSay {
  sexpr::Value message;
  friend bool operator==(const CoachSay&, const CoachSay&) = default;
};

// `(change_player_type UNUM TYPE)`, or `(change_player_type UNUM goalie)`
// when `type` is empty.
struct CoachChangePlayerType {
  int unum = 0;
  std::optional<int> type;
  friend bool operator==(const CoachChangePlayerType&, const CoachChangePlayerType&) = default;
};

// `(team_graphic (X Y "XPM" …))`: one 8×8 tile of the team logo; `xpm` holds
// the XPM lines without quotes.
struct TeamGraphic {
  unsigned x = 0;
  unsigned y = 0;
  std::vector<std::string> xpm;
  friend bool operator==(const TeamGraphic&, const TeamGraphic&) = default;
};

using OnlineCoachCommand = std::variant<Look, CheckBall, TeamNames, Eye, CoachSay,
                                        CoachChangePlayerType, TeamGraphic, Compression, Done,
                                        Bye>;

// Parses one online coach datagram (trailing NULs ignored). Errors carry
// rcssserver's tokens: illegal_command_form, could_not_parse_say (say
// without a readable CLANG message: one of the seven message heads with
// arguments, freeform with exactly one string; deeper CLANG syntax is not
// checked), invalid_xpm_data (team_graphic whose tile is not a list of
// strings), unknown_command. Pre-v7 coaches' plain-text say is not read.
[[nodiscard]] tl::expected<OnlineCoachCommand, CommandError> parse_online_coach_command(
    std::string_view text);

// The canonical text of `command`, e.g. `(say (freeform "hi all"))`.
[[nodiscard]] std::string to_string(const OnlineCoachCommand& command);

inline constexpr const char* kCouldNotParseSay = "could_not_parse_say";
inline constexpr const char* kInvalidXpmData = "invalid_xpm_data";

}  // namespace hamr::rcss::commands
