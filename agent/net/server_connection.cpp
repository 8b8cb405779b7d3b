#include "agent/net/server_connection.hpp"

#include <fmt/format.h>

#include <utility>

namespace hamr::agent::net {
namespace {

namespace sensors = rcss::sensors;

NetError socket_error(SocketError error) {
  switch (error) {
    case SocketError::Timeout:
      return {NetErrorKind::Silent, "no datagram within the timeout"};
    case SocketError::Interrupted:
      return {NetErrorKind::Interrupted, "interrupted by a signal"};
    case SocketError::Resolve:
    case SocketError::System:
    case SocketError::Refused:
      break;
  }
  return {NetErrorKind::Socket, std::string(to_string(error))};
}

std::string init_text(const ConnectOptions& options) {
  if (options.reconnect_unum) {
    return fmt::format("(reconnect {} {})", options.team, *options.reconnect_unum);
  }
  return fmt::format("(init {} (version {}){})", options.team, options.version,
                     options.goalie ? " (goalie)" : "");
}

}  // namespace

std::string_view to_string(NetErrorKind kind) {
  switch (kind) {
    case NetErrorKind::Socket:
      return "socket";
    case NetErrorKind::NoReply:
      return "no_reply";
    case NetErrorKind::Rejected:
      return "rejected";
    case NetErrorKind::IncompleteInitSequence:
      return "incomplete_init_sequence";
    case NetErrorKind::Silent:
      return "silent";
    case NetErrorKind::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

ServerConnection::ServerConnection(DatagramSocket socket, Welcome welcome,
                                   rcss::sensors::ServerMessage reply)
    : socket_(std::move(socket)), welcome_(welcome) {
  init_messages_.push_back(std::move(reply));
}

tl::expected<ServerConnection, NetError> ServerConnection::connect(const ConnectOptions& options) {
  auto socket = DatagramSocket::open(options.transport, options.host, options.port);
  if (!socket) {
    return tl::make_unexpected(socket_error(socket.error()));
  }
  auto welcome = handshake(*socket, options);
  if (!welcome) {
    return tl::make_unexpected(welcome.error());
  }
  ServerConnection connection(std::move(*socket), welcome->first, std::move(welcome->second));
  if (auto gathered = connection.gather_init_sequence(options.init_sequence_timeout); !gathered) {
    return tl::make_unexpected(gathered.error());
  }
  return connection;
}

tl::expected<std::pair<Welcome, rcss::sensors::ServerMessage>, NetError>
ServerConnection::handshake(DatagramSocket& socket, const ConnectOptions& options) {
  const std::string text = init_text(options);
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    socket.reset_server_endpoint();
    // A local server not up yet refuses the init (UDP loses it silently):
    // either way the attempt waits out its timeout and the next one tries.
    if (auto sent = socket.send_to_init_port(text); !sent && sent.error() != SocketError::Refused) {
      return tl::make_unexpected(socket_error(sent.error()));
    }
    // A reply can be preceded by nothing else: the server answers the init
    // first. Anything unparsable here is junk from an earlier life of the
    // port; wait for the next datagram within this attempt.
    const auto deadline = std::chrono::steady_clock::now() + options.reply_timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      auto reply = socket.receive(left);
      if (!reply) {
        if (reply.error() == SocketError::Timeout) {
          break;
        }
        return tl::make_unexpected(socket_error(reply.error()));
      }
      auto message = sensors::parse_server_message(*reply);
      if (!message) {
        continue;
      }
      if (const auto* init = std::get_if<sensors::PlayerInitReply>(&*message)) {
        return std::pair{Welcome{init->side, init->unum, init->play_mode, false}, *message};
      }
      if (const auto* again = std::get_if<sensors::ReconnectReply>(&*message)) {
        return std::pair{
            Welcome{again->side, options.reconnect_unum.value_or(0), again->play_mode, true},
            *message};
      }
      if (std::holds_alternative<sensors::Error>(*message) ||
          std::holds_alternative<sensors::Warning>(*message)) {
        return tl::make_unexpected(NetError{NetErrorKind::Rejected, std::string(*reply)});
      }
    }
  }
  return tl::make_unexpected(NetError{
      NetErrorKind::NoReply,
      fmt::format("no reply from {} after {} attempts",
                  welcome_address(options.transport, options.host, options.port),
                  options.attempts)});
}

tl::expected<void, NetError> ServerConnection::gather_init_sequence(
    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!info_.complete()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return tl::make_unexpected(NetError{NetErrorKind::IncompleteInitSequence,
                                          "server_param, player_param or player_type missing"});
    }
    auto text = socket_.receive(left);
    if (!text) {
      if (text.error() == SocketError::Timeout) {
        continue;
      }
      return tl::make_unexpected(socket_error(text.error()));
    }
    Pending incoming{std::string(*text), sensors::parse_server_message(*text)};
    if (incoming.message) {
      auto taken = info_.absorb(*incoming.message);
      if (!taken) {
        return tl::make_unexpected(NetError{NetErrorKind::IncompleteInitSequence, taken.error()});
      }
      if (*taken) {
        init_messages_.push_back(std::move(*incoming.message));
        continue;
      }
    }
    pending_.push_back(std::move(incoming));
  }
  return {};
}

tl::expected<Incoming, NetError> ServerConnection::receive(std::chrono::milliseconds silence) {
  if (!pending_.empty()) {
    Pending next = std::move(pending_.front());
    pending_.pop_front();
    pending_text_ = std::move(next.text);
    return Incoming{pending_text_, std::move(next.message)};
  }
  auto text = socket_.receive(silence);
  if (!text) {
    return tl::make_unexpected(socket_error(text.error()));
  }
  Incoming incoming{*text, sensors::parse_server_message(*text)};
  if (incoming.message) {
    // A malformed late parameter message keeps the earlier values; the
    // caller still sees it and may log it.
    (void)info_.absorb(*incoming.message);
  }
  return incoming;
}

tl::expected<void, NetError> ServerConnection::send(std::string_view commands) {
  if (commands.empty()) {
    return {};
  }
  // Locally a server socket that is gone (our player disconnected, or the
  // server left) refuses the datagram, where UDP loses it silently: lost
  // alike, so that a robot lives on the same on both transports until the
  // silence timeout or its manager's kill (the manager counts on that).
  if (auto sent = socket_.send(commands); !sent && sent.error() != SocketError::Refused) {
    return tl::make_unexpected(socket_error(sent.error()));
  }
  return {};
}

tl::expected<void, NetError> ServerConnection::done() { return send("(done)"); }

tl::expected<void, NetError> ServerConnection::send_with_done(std::string_view commands) {
  std::string datagram;
  datagram.reserve(commands.size() + 6);
  datagram.append(commands);
  datagram.append("(done)");
  return send(datagram);
}

tl::expected<void, NetError> ServerConnection::bye() { return send("(bye)"); }

}  // namespace hamr::agent::net
