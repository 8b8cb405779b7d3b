#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rcss/commands/player_command.hpp"
#include "rcss/side.hpp"
#include "sim/clock/clock.hpp"
#include "sim/net/datagram.hpp"

namespace hamr::sim::match {

// One connected client of the simulator and the server-side socket that
// serves it (rcssserver gives every client its own socket on an ephemeral
// port). A plain record owned by the Server; not thread-safe.
struct Client {
  enum class Kind { Player, Trainer, OnlineCoach, Monitor };

  // A player datagram received this cycle, parsed on arrival and executed
  // just before the next step (in a seeded random order across players, so
  // a match does not depend on the order datagrams raced in).
  struct Pending {
    std::string text;
    rcss::commands::PlayerCommandParse parse;
  };

  clock::ClientId id = 0;
  Kind kind = Kind::Player;
  net::SocketId socket = 0;  // the client's own server socket
  net::Endpoint endpoint;    // where the client sends from
  int version = 0;           // protocol version (truncated)
  // v8+ players, trainers and coaches, v2+ monitors: anything sent to the
  // well-known port after init gets `(error only_init_allowed_on_init_port)`.
  bool enforce_dedicated_port = false;

  int slot = -1;                       // Player: side_index·11 + unum − 1
  rcss::Side side = rcss::Side::Left;  // OnlineCoach: its team
  std::string coach_name;              // OnlineCoach: optional name
  bool eye = false;                    // Trainer / OnlineCoach: see_global on
  bool ear = false;                    // Trainer: hears players
  int clang_min = 0;                   // Player: declared CLANG range
  int clang_max = 0;

  // zlib level after `(compression L)`, −1 for none: every datagram both
  // ways is then a zlib stream (sim/net/compression.hpp).
  int compression = -1;

  // Synch mode: missed a (done) deadline and is not waited for until it
  // sends something again.
  bool lagging = false;

  std::vector<Pending> pending;
};

}  // namespace hamr::sim::match
