#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "agent/coach/type_assignment.hpp"
#include "agent/net/datagram_socket.hpp"
#include "rcss/side.hpp"

namespace hamr::agent::coach {

// How the coach reaches the server and whose coach it is.
struct CoachOptions {
  // As a robot's (net::ConnectOptions::transport): locally, host is unused.
  net::Transport transport = net::Transport::Udp;
  std::string host = "127.0.0.1";
  // The server's online-coach port (server::olcoach_port).
  std::uint16_t port = 6002;
  std::string team = "HAMR";
  // The coach protocol version we speak.
  int version = 19;
  // The goalie's number when the server's look does not mark one.
  int goalie = 1;
  // How long one init attempt, one look and one change_player_type wait for
  // the reply, and how many init attempts are made.
  std::chrono::milliseconds reply_timeout{1000};
  int attempts = 5;
};

// A type the server refused for a player, with its reply's token
// (no_such_player, no_left_of_that_type, …, or no_reply).
struct RefusedChoice {
  TypeChoice choice;
  std::string reason;
  friend bool operator==(const RefusedChoice&, const RefusedChoice&) = default;
};

// What one coaching session did.
struct TypeReport {
  rcss::Side side = rcss::Side::Left;
  // The players the server's look showed on the pitch, in number order.
  std::vector<int> on_pitch;
  // Choices the server confirmed with `(ok change_player_type …)`.
  std::vector<TypeChoice> chosen;
  std::vector<RefusedChoice> refused;
};

// The team's online coach (rcssserver's §8.2 protocol, hamr-sim or
// rcssserver alike): connects on the online-coach port with
// `(init TEAM (version V))` (the team must have a player on the pitch
// already), reads the parameters and the heterogeneous player types the
// server sends, asks `(look)` which of the team's players are on the pitch,
// picks their types by assign_types and sends one `(change_player_type
// UNUM TYPE)` per player, each answered before the next, then says `(bye)`.
// Meant to run once every player is in and before the kick-off: the server
// assigns the types of players nobody chose at the kick-off, and after it
// a team may substitute only subs_max times and never during play_on. The
// coach never turns its eye on (no `see_global`), so a synchronous server
// never waits for it. Errors (a sentence): no reply,
// the server's init refusal, incomplete parameters, no look reply.
[[nodiscard]] tl::expected<TypeReport, std::string> choose_player_types(
    const CoachOptions& options);

// The report as one JSON line for the manager:
// {"type":"coach_types","team":T,"side":"l","on_pitch":[1,2],
//  "types":[{"unum":1,"type":0,"role":"goalie"},…],
//  "refused":[{"unum":U,"type":N,"role":R,"reason":"…"}]}.
std::string report_json(const TypeReport& report, const std::string& team);

}  // namespace hamr::agent::coach
