#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/params/player_params.hpp"
#include "rcss/params/server_params.hpp"

namespace hamr::sim::match {

// Everything hamr-sim is told on its command line: every rcssserver
// `server::` and `player::` parameter plus our own settings. A plain value.
struct Options {
  rcss::params::ServerParams server;
  rcss::params::PlayerParams player;

  // hamr::bind_address — the address every socket binds (loopback unless
  // told otherwise).
  std::string bind_address = "127.0.0.1";
  // hamr::local_sockets — also serve each welcome port P by the local
  // transport: an AF_UNIX datagram socket at the abstract name
  // "hamr-rcss:P" (docs/simulator.md, Local transport).
  bool local_sockets = false;
  // hamr::seed — seeds the match's random generator (and the player types
  // unless player::random_seed is set). Empty: drawn from std::random_device.
  std::optional<std::uint32_t> seed;
  // server::synch_timeout_ms — synch mode: how long one cycle waits for
  // missing (done)s. rcssserver hard-codes 1250 ms; it has no such option.
  int synch_timeout_ms = 200;
  // hamr::result_file — where the result JSON is written; empty: into the
  // game log folder as <log name>.json (nowhere but stdout without a game log).
  std::string result_file;
  // hamr::expected_players — how many players the match is waiting for
  // (both teams together, 1..22); 0: not said. Before the first kick-off,
  // kick_off_wait counts once that many are connected (instead of 22), and
  // in synch mode step S at TIME 0 is not taken before min(S, N) players
  // are connected: a team whose players join one after another, each once
  // the previous one has decided, gets each of them in before the same
  // step however long it takes to start (docs/simulator.md, Determinism).
  int expected_players = 0;
  // --help / -h was given.
  bool help = false;
  // --check-options was given: parse and validate, then exit (0, or the
  // error and 2) without opening a socket — what a match start would say.
  bool check_only = false;
};

// Parses the arguments after the program name. Accepted forms, for every
// `server::NAME`, `player::NAME` and `hamr::NAME` option:
//   server::NAME=VALUE   --server::NAME=VALUE   -server::NAME VALUE
//   --server::NAME VALUE
// and `--help`/`-h`, `--check-options`. A boolean option given without a value (at the end or
// followed by another option) means true. Errors: a message naming the
// offending argument (unknown option, bad value, missing value).
[[nodiscard]] tl::expected<Options, std::string> parse_options(
    const std::vector<std::string>& args);

// The --help text: usage, our own options, then every server:: and
// player:: parameter with its default.
[[nodiscard]] std::string options_help();

}  // namespace hamr::sim::match
