#include "agent/coach/online_coach.hpp"

#include <algorithm>
#include <optional>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "agent/net/server_info.hpp"
#include "agent/net/datagram_socket.hpp"
#include "rcss/sensors/server_message.hpp"

namespace hamr::agent::coach {

namespace {

namespace sensors = rcss::sensors;
using Clock = std::chrono::steady_clock;

// The next parsed message within `deadline`; nullopt when the time is up.
// Unparsable datagrams (the v8+ `(clang (ver …))` notices, for one) are
// skipped.
tl::expected<std::optional<sensors::ServerMessage>, std::string> next_message(
    net::DatagramSocket& socket, Clock::time_point deadline) {
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      return std::nullopt;
    }
    auto text = socket.receive(left);
    if (!text) {
      if (text.error() == net::SocketError::Timeout) {
        return std::nullopt;
      }
      return tl::unexpected(fmt::format("receive failed: {}", net::to_string(text.error())));
    }
    if (auto message = sensors::parse_server_message(*text)) {
      return std::optional<sensors::ServerMessage>(std::move(*message));
    }
  }
}

// The first `(ok TOKEN …)`, `(warning …)` or `(error …)` within the reply
// timeout: the server answers each coach command with one of them.
struct Reply {
  bool ok = false;
  std::string token;
  std::vector<rcss::sexpr::Value> args;
};

tl::expected<std::optional<Reply>, std::string> reply_to(net::DatagramSocket& socket,
                                                         std::string_view ok_token,
                                                         std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    auto message = next_message(socket, deadline);
    if (!message) {
      return tl::unexpected(message.error());
    }
    if (!*message) {
      return std::nullopt;
    }
    if (const auto* ok = std::get_if<sensors::Ok>(&**message); ok && ok->token == ok_token) {
      return Reply{true, ok->token, ok->args};
    }
    if (const auto* warning = std::get_if<sensors::Warning>(&**message)) {
      return Reply{false, warning->token, warning->args};
    }
    if (const auto* error = std::get_if<sensors::Error>(&**message)) {
      return Reply{false, error->token, error->args};
    }
  }
}

// Our players in a look reply's objects `((p "TEAM" N [goalie]) X Y …)`:
// their numbers, and the goalie's if one is marked.
struct Seen {
  std::vector<int> unums;
  std::optional<int> goalie;
};

Seen our_players(const std::vector<rcss::sexpr::Value>& look_args, const std::string& team) {
  Seen seen;
  for (const auto& object : look_args) {
    if (!object.is_list() || object.size() == 0 || !object[0].is_list()) {
      continue;
    }
    const auto& name = object[0];
    if (name.head() != "p" || name.size() < 3 || !name[1].is_string() ||
        name[1].text() != team) {
      continue;
    }
    const auto unum = name[2].as_int();
    if (!unum || *unum < 1 || *unum > 11) {
      continue;
    }
    seen.unums.push_back(static_cast<int>(*unum));
    if (name.size() > 3 && name[3].is_symbol("goalie")) {
      seen.goalie = static_cast<int>(*unum);
    }
  }
  std::sort(seen.unums.begin(), seen.unums.end());
  return seen;
}

}  // namespace

tl::expected<TypeReport, std::string> choose_player_types(const CoachOptions& options) {
  const std::string server = net::welcome_address(options.transport, options.host, options.port);
  auto socket = net::DatagramSocket::open(options.transport, options.host, options.port);
  if (!socket) {
    return tl::unexpected(
        fmt::format("cannot open a socket to {}: {}", server, net::to_string(socket.error())));
  }
  TypeReport report;
  // The init, retried: UDP may lose it, or the server may still be binding
  // (a local server not bound yet refuses it).
  const std::string init = fmt::format("(init {} (version {}))", options.team, options.version);
  bool joined = false;
  for (int attempt = 0; attempt < options.attempts && !joined; ++attempt) {
    socket->reset_server_endpoint();
    if (auto sent = socket->send_to_init_port(init);
        !sent && sent.error() != net::SocketError::Refused) {
      return tl::unexpected(fmt::format("cannot send the init: {}", net::to_string(sent.error())));
    }
    const auto deadline = Clock::now() + options.reply_timeout;
    while (!joined) {
      auto message = next_message(*socket, deadline);
      if (!message) {
        return tl::unexpected(message.error());
      }
      if (!*message) {
        break;
      }
      if (const auto* reply = std::get_if<sensors::CoachInitReply>(&**message)) {
        report.side = reply->side.value_or(rcss::Side::Left);
        joined = true;
      } else if (const auto* error = std::get_if<sensors::Error>(&**message)) {
        return tl::unexpected(fmt::format("the server refused the coach: {}", error->token));
      }
    }
  }
  if (!joined) {
    return tl::unexpected(
        fmt::format("no reply from {} to {} init attempts", server, options.attempts));
  }

  net::ServerInfo info;
  const auto params_deadline = Clock::now() + 2 * options.reply_timeout;
  while (!info.complete()) {
    auto message = next_message(*socket, params_deadline);
    if (!message) {
      return tl::unexpected(message.error());
    }
    if (!*message) {
      return tl::unexpected(
          std::string("the server's parameters and player types did not all arrive"));
    }
    if (auto absorbed = info.absorb(**message); !absorbed) {
      return tl::unexpected("bad parameter message: " + absorbed.error());
    }
  }

  if (auto sent = socket->send("(look)"); !sent) {
    return tl::unexpected(fmt::format("cannot send look: {}", net::to_string(sent.error())));
  }
  auto look = reply_to(*socket, "look", options.reply_timeout);
  if (!look) {
    return tl::unexpected(look.error());
  }
  if (!*look || !(*look)->ok) {
    return tl::unexpected(std::string("the server did not answer the coach's look"));
  }
  const Seen seen = our_players((*look)->args, options.team);
  report.on_pitch = seen.unums;

  std::vector<rcss::params::PlayerType> types;
  for (const auto& [id, type] : info.types()) {
    if (id != static_cast<int>(types.size())) {
      return tl::unexpected(fmt::format("player type {} is missing", types.size()));
    }
    types.push_back(type);
  }
  const auto choices = assign_types(types, *info.server(), *info.player(), seen.unums,
                                    seen.goalie.value_or(options.goalie));
  for (const TypeChoice& choice : choices) {
    const std::string command =
        fmt::format("(change_player_type {} {})", choice.unum, choice.type);
    if (auto sent = socket->send(command); !sent) {
      return tl::unexpected(fmt::format("cannot send {}: {}", command,
                                        net::to_string(sent.error())));
    }
    auto reply = reply_to(*socket, "change_player_type", options.reply_timeout);
    if (!reply) {
      return tl::unexpected(reply.error());
    }
    if (!*reply) {
      report.refused.push_back({choice, "no_reply"});
    } else if ((*reply)->ok) {
      report.chosen.push_back(choice);
    } else {
      report.refused.push_back({choice, (*reply)->token});
    }
  }
  // Leaving is best effort: the types stay whether or not the bye arrives.
  (void)socket->send("(bye)");
  return report;
}

std::string report_json(const TypeReport& report, const std::string& team) {
  const auto choice_json = [](const TypeChoice& choice) {
    return nlohmann::json{
        {"unum", choice.unum}, {"type", choice.type}, {"role", to_string(choice.role)}};
  };
  nlohmann::json types = nlohmann::json::array();
  for (const auto& choice : report.chosen) {
    types.push_back(choice_json(choice));
  }
  nlohmann::json refused = nlohmann::json::array();
  for (const auto& one : report.refused) {
    auto entry = choice_json(one.choice);
    entry["reason"] = one.reason;
    refused.push_back(std::move(entry));
  }
  return nlohmann::json{{"type", "coach_types"},
                        {"team", team},
                        {"side", std::string(1, rcss::side_char(report.side))},
                        {"on_pitch", report.on_pitch},
                        {"types", std::move(types)},
                        {"refused", std::move(refused)}}
      .dump();
}

}  // namespace hamr::agent::coach
