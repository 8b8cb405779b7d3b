#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tl/expected.hpp>

#include "agent/net/server_info.hpp"
#include "agent/net/datagram_socket.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/sensors/server_message.hpp"
#include "rcss/side.hpp"

namespace hamr::agent::net {

// How to reach the server and who we are.
struct ConnectOptions {
  // Udp: host:port. Local: the abstract name local_welcome_name(port),
  // host unused (hamr-sim only; docs/agent.md).
  Transport transport = Transport::Udp;
  std::string host = "127.0.0.1";
  std::uint16_t port = 6000;
  std::string team = "HAMR";
  bool goalie = false;
  // The player protocol version we speak.
  int version = 19;
  // Reconnect as this uniform number instead of a fresh init.
  std::optional<int> reconnect_unum;
  // How long one init (or reconnect) attempt waits for the reply.
  std::chrono::milliseconds reply_timeout{1000};
  int attempts = 5;
  // How long connect() waits for the parameter messages after the reply.
  std::chrono::milliseconds init_sequence_timeout{2000};
};

// Why connecting or receiving failed.
enum class NetErrorKind {
  // The host did not resolve, or a socket call failed (a send to a local
  // server that is gone, too).
  Socket,
  // No reply to any init attempt.
  NoReply,
  // The server answered (error …) or (warning …) to the init.
  Rejected,
  // The parameter messages did not all arrive.
  IncompleteInitSequence,
  // receive(): nothing within the silence timeout.
  Silent,
  // receive(): a signal interrupted the wait.
  Interrupted,
};

struct NetError {
  NetErrorKind kind = NetErrorKind::Socket;
  // Details for the log, e.g. the server's error token.
  std::string detail;
};

std::string_view to_string(NetErrorKind kind);

// What the init (or reconnect) reply told us.
struct Welcome {
  rcss::Side side = rcss::Side::Left;
  int unum = 0;
  std::optional<rcss::PlayMode> play_mode;
  bool reconnected = false;
};

// One datagram from the server after the handshake: its text and, when it
// parsed, the typed message. Unparsable texts are kept so they can be
// logged and skipped. `text` is the connection's buffer, valid until its
// next receive() (the message owns its data).
struct Incoming {
  std::string_view text;
  tl::expected<rcss::sensors::ServerMessage, rcss::sensors::SensorError> message;
};

// A player's connection to an RCSS server (hamr-sim or rcssserver): the
// init or reconnect handshake, the init sequence (server_param,
// player_param, player_type…, gathered into ServerInfo), then datagrams in
// and commands out on the server's per-client port, and bye. Every wait is a
// poll(2) with a timeout, never a busy loop. Owns its socket; movable, not
// copyable; not thread-safe (one robot thread drives it).
class ServerConnection {
 public:
  // Opens a socket, sends `(init TEAM (version V)[ (goalie)])` (or
  // `(reconnect TEAM UNUM)`) up to `attempts` times until the server
  // answers, then gathers the parameter messages. Sensor messages that
  // arrive meanwhile are kept for receive(). Errors: Socket, NoReply,
  // Rejected (with the server's reply), IncompleteInitSequence.
  [[nodiscard]] static tl::expected<ServerConnection, NetError> connect(
      const ConnectOptions& options);

  [[nodiscard]] const Welcome& welcome() const { return welcome_; }
  [[nodiscard]] const ServerInfo& info() const { return info_; }
  // The init (or reconnect) reply and the parameter messages, as received,
  // so a world model can be fed the whole conversation.
  [[nodiscard]] const std::vector<rcss::sensors::ServerMessage>& init_messages() const {
    return init_messages_;
  }

  // The next datagram, waiting up to `silence` (its text valid until the
  // next call). Parameter messages that
  // come later (a server may resend them) update info(). Errors: Silent,
  // Interrupted, Socket.
  [[nodiscard]] tl::expected<Incoming, NetError> receive(std::chrono::milliseconds silence);

  // Sends one datagram of commands (canonical text, e.g. "(dash 80)(say
  // \"x\")"); empty texts are not sent. A datagram the server's socket
  // refuses (local transport, that socket closed) is lost without an error,
  // as over UDP.
  [[nodiscard]] tl::expected<void, NetError> send(std::string_view commands);
  // `(done)`: ends our part of a synchronous-mode cycle.
  [[nodiscard]] tl::expected<void, NetError> done();
  // The cycle's commands and `(done)` in one datagram, e.g. "(dash 80)(done)",
  // or `(done)` alone when `commands` is empty: one datagram per robot and
  // cycle instead of two. Player commands are a sequence in rcssserver's
  // grammar as in hamr-sim's, so the server executes the same commands and
  // counts the same (done).
  [[nodiscard]] tl::expected<void, NetError> send_with_done(std::string_view commands);
  // `(bye)`: leaves the match.
  [[nodiscard]] tl::expected<void, NetError> bye();

  // The server's per-client port (where commands go) over UDP; the welcome
  // port locally (DatagramSocket::server_port()).
  [[nodiscard]] std::uint16_t server_port() const { return socket_.server_port(); }
  // Where commands go, for logs (DatagramSocket::server_address()).
  [[nodiscard]] std::string server_address() const { return socket_.server_address(); }

 private:
  ServerConnection(DatagramSocket socket, Welcome welcome, rcss::sensors::ServerMessage reply);

  [[nodiscard]] static tl::expected<std::pair<Welcome, rcss::sensors::ServerMessage>, NetError>
  handshake(DatagramSocket& socket,
                                                                 const ConnectOptions& options);
  [[nodiscard]] tl::expected<void, NetError> gather_init_sequence(std::chrono::milliseconds timeout);

  DatagramSocket socket_;
  Welcome welcome_;
  ServerInfo info_;
  std::vector<rcss::sensors::ServerMessage> init_messages_;
  // Sensor messages that came during the init sequence, with their texts,
  // for receive(); the text of the one it returned last is pending_text_.
  struct Pending {
    std::string text;
    tl::expected<rcss::sensors::ServerMessage, rcss::sensors::SensorError> message;
  };
  std::deque<Pending> pending_;
  std::string pending_text_;
};

}  // namespace hamr::agent::net
