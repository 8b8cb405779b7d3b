#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rcss/play_mode.hpp"
#include "rcss/sexpr/value.hpp"
#include "rcss/side.hpp"

namespace hamr::rcss::sensors {

// The short server→client messages other than the sensors (spec §1, §3.5,
// §8): init replies, ok/error/warning, type changes, score, and the
// parameter messages (kept as parsed values; rcss_params reads them with
// from_message). All plain value types.

// `(init SIDE UNUM PLAYMODE)`: a player's init reply.
struct PlayerInitReply {
  Side side = Side::Left;
  int unum = 0;
  std::string play_mode_name;
  std::optional<PlayMode> play_mode;  // empty for a name we do not know
  friend bool operator==(const PlayerInitReply&, const PlayerInitReply&) = default;
};

// `(reconnect SIDE PLAYMODE)`.
struct ReconnectReply {
  Side side = Side::Left;
  std::string play_mode_name;
  std::optional<PlayMode> play_mode;
  friend bool operator==(const ReconnectReply&, const ReconnectReply&) = default;
};

// `(init ok)` (trainer, old online coaches) or `(init SIDE ok)` (online
// coach v6+).
struct CoachInitReply {
  std::optional<Side> side;
  friend bool operator==(const CoachInitReply&, const CoachInitReply&) = default;
};

// `(think)`: synchronous mode, time to decide.
struct Think {
  friend bool operator==(const Think&, const Think&) = default;
};

// `(ok TOKEN ARGS…)`, e.g. `(ok synch_see)`, `(ok compression 1)`,
// `(ok clang (ver 7 8))`, `(ok look 0 …)`.
struct Ok {
  std::string token;
  std::vector<sexpr::Value> args;
  friend bool operator==(const Ok&, const Ok&) = default;
};

// `(error TOKEN ARGS…)`, e.g. `(error illegal_command_form)`; `(error no team
// with name X)` has token "no" and the rest as args.
struct Error {
  std::string token;
  std::vector<sexpr::Value> args;
  friend bool operator==(const Error&, const Error&) = default;
};

// `(warning TOKEN ARGS…)`, e.g. `(warning message_not_null_terminated)`.
struct Warning {
  std::string token;
  std::vector<sexpr::Value> args;
  friend bool operator==(const Warning&, const Warning&) = default;
};

// `(change_player_type UNUM TYPE)` (own team), `(change_player_type UNUM)`
// (opponent) or `(change_player_type SIDE UNUM goalie)` (v16+).
struct ChangePlayerType {
  std::optional<Side> side;  // only in the goalie form
  int unum = 0;
  std::optional<int> type;
  bool goalie = false;
  friend bool operator==(const ChangePlayerType&, const ChangePlayerType&) = default;
};

// `(score TIME OUR OPP)`.
struct Score {
  int time = 0;
  int our = 0;
  int opp = 0;
  friend bool operator==(const Score&, const Score&) = default;
};

// `(server_param (NAME VALUE)…)`.
struct ServerParamMessage {
  sexpr::Value value;
  friend bool operator==(const ServerParamMessage&, const ServerParamMessage&) = default;
};

// `(player_param (NAME VALUE)…)`.
struct PlayerParamMessage {
  sexpr::Value value;
  friend bool operator==(const PlayerParamMessage&, const PlayerParamMessage&) = default;
};

// `(player_type (id N)(NAME VALUE)…)`; `id` is read for convenience.
struct PlayerTypeMessage {
  int id = 0;
  sexpr::Value value;
  friend bool operator==(const PlayerTypeMessage&, const PlayerTypeMessage&) = default;
};

}  // namespace hamr::rcss::sensors
