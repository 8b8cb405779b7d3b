#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rcss/commands/command_error.hpp"
#include "rcss/commands/team_ref.hpp"
#include "rcss/commands/view_mode.hpp"

namespace hamr::rcss::commands {

// The commands a player sends to the simulator (spec §2), one struct each,
// holding the arguments exactly as parsed: ranges are not clamped here, that
// is the simulator's job. All are plain value types.

// `(dash POWER)` or `(dash POWER DIR)`; a missing direction means 0.
struct Dash {
  double power = 0.0;
  std::optional<double> direction;
  friend bool operator==(const Dash&, const Dash&) = default;
};

// One leg of the bipedal dash.
struct LegDash {
  double power = 0.0;
  double direction = 0.0;
  friend bool operator==(const LegDash&, const LegDash&) = default;
};

// `(dash (l P D) (r P D))`, either order, or only one of the legs.
// At least one leg is set.
struct BipedalDash {
  std::optional<LegDash> left;
  std::optional<LegDash> right;
  friend bool operator==(const BipedalDash&, const BipedalDash&) = default;
};

// `(turn MOMENT)`, degrees.
struct Turn {
  double moment = 0.0;
  friend bool operator==(const Turn&, const Turn&) = default;
};

// `(turn_neck ANGLE)`, degrees.
struct TurnNeck {
  double moment = 0.0;
  friend bool operator==(const TurnNeck&, const TurnNeck&) = default;
};

// `(kick POWER DIR)`.
struct Kick {
  double power = 0.0;
  double direction = 0.0;
  friend bool operator==(const Kick&, const Kick&) = default;
};

// `(long_kick POWER DIR)`: parsed, but has no effect in rcssserver 19.
struct LongKick {
  double power = 0.0;
  double direction = 0.0;
  friend bool operator==(const LongKick&, const LongKick&) = default;
};

// `(tackle POWER_OR_DIR [on|off|true|false])`; `foul` is empty when absent.
struct Tackle {
  double direction = 0.0;
  std::optional<bool> foul;
  friend bool operator==(const Tackle&, const Tackle&) = default;
};

// `(catch DIR)`.
struct Catch {
  double direction = 0.0;
  friend bool operator==(const Catch&, const Catch&) = default;
};

// `(move X Y)`, in the player's own-team frame.
struct Move {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Move&, const Move&) = default;
};

// `(say "MSG")` or the unquoted `(say MSG)`; `message` has no quotes. The
// parser does not apply say_msg_size (the simulator drops long messages).
struct Say {
  std::string message;
  friend bool operator==(const Say&, const Say&) = default;
};

// `(attentionto TEAM UNUM)`; no target means `(attentionto off)`.
struct AttentionTo {
  struct Target {
    TeamRef team;
    int unum = 0;
    friend bool operator==(const Target&, const Target&) = default;
  };
  std::optional<Target> target;
  friend bool operator==(const AttentionTo&, const AttentionTo&) = default;
};

// `(change_view WIDTH [QUALITY])`; an absent quality means high.
struct ChangeView {
  ViewWidth width = ViewWidth::Normal;
  std::optional<ViewQuality> quality;
  friend bool operator==(const ChangeView&, const ChangeView&) = default;
};

// `(pointto DIST DIR)`; no target means `(pointto off)`.
struct PointTo {
  struct Target {
    double distance = 0.0;
    double direction = 0.0;
    friend bool operator==(const Target&, const Target&) = default;
  };
  std::optional<Target> target;
  friend bool operator==(const PointTo&, const PointTo&) = default;
};

// `(change_focus DIST_MOMENT DIR_MOMENT)`.
struct ChangeFocus {
  double distance_moment = 0.0;
  double direction_moment = 0.0;
  friend bool operator==(const ChangeFocus&, const ChangeFocus&) = default;
};

// Which kind of heard message an `ear` command switches.
enum class EarMode { Partial, Complete };

// `(ear (on|off [TEAM] [MODE]))`; an absent team means both teams, an absent
// mode both modes.
struct Ear {
  bool on = true;
  std::optional<TeamRef> team;
  std::optional<EarMode> mode;
  friend bool operator==(const Ear&, const Ear&) = default;
};

// `(synch_see)`.
struct SynchSee {
  friend bool operator==(const SynchSee&, const SynchSee&) = default;
};

// `(gaussian_see)`.
struct GaussianSee {
  friend bool operator==(const GaussianSee&, const GaussianSee&) = default;
};

// `(sense_body)`.
struct SenseBody {
  friend bool operator==(const SenseBody&, const SenseBody&) = default;
};

// `(score)`.
struct Score {
  friend bool operator==(const Score&, const Score&) = default;
};

// `(clang (ver MIN MAX))`.
struct Clang {
  int min = 0;
  int max = 0;
  friend bool operator==(const Clang&, const Clang&) = default;
};

// `(compression LEVEL)`; also used by trainers, coaches and monitors.
struct Compression {
  int level = 0;
  friend bool operator==(const Compression&, const Compression&) = default;
};

// `(done)`; also used by trainers and coaches.
struct Done {
  friend bool operator==(const Done&, const Done&) = default;
};

// `(bye)`; also used by online coaches.
struct Bye {
  friend bool operator==(const Bye&, const Bye&) = default;
};

using PlayerCommand =
    std::variant<Dash, BipedalDash, Turn, TurnNeck, Kick, LongKick, Tackle, Catch, Move, Say,
                 AttentionTo, ChangeView, PointTo, ChangeFocus, Ear, SynchSee, GaussianSee,
                 SenseBody, Score, Clang, Compression, Done, Bye>;

// What one datagram from a player held: the commands parsed, in order, up to
// the first error, and that error if there was one. rcssserver executes the
// commands completed before the error and then answers
// `(error illegal_command_form)` for the whole datagram.
struct [[nodiscard]] PlayerCommandParse {
  std::vector<PlayerCommand> commands;
  std::optional<CommandError> error;
};

// Parses a player datagram with rcssserver's grammar (player_command_tok.lpp /
// player_command_parser.ypp): numbers `[+-]?d+`, `[+-]?d*.d+` and exponent
// forms (`100.` is an error), several commands per datagram, keywords such as
// `l`/`r`/`on` matched before bare strings, `(say MSG)` unquoted consuming the
// rest of the datagram up to its last `)`, quoted say text in
// `[0-9A-Za-z().+-*/?<>_ ]`. An empty datagram is an error. Trailing NUL
// bytes are ignored. Never throws; work is linear in the text length.
PlayerCommandParse parse_player_commands(std::string_view text);

// The canonical text a client sends for `command`, e.g. `(dash 100 30)`,
// `(say "hello")`, `(ear (on our partial))`; numbers in their shortest
// round-trip decimal form, which rcssserver's scanner accepts, so
// parse_player_commands(to_string(c)) yields c again for every finite c.
[[nodiscard]] std::string to_string(const PlayerCommand& command);

}  // namespace hamr::rcss::commands
