#include "rcss/sensors/server_message.hpp"

#include <fmt/format.h>

#include "rcss/sensors/fields.hpp"
#include "rcss/sexpr/document.hpp"

namespace hamr::rcss::sensors {
namespace {

using Parsed = tl::expected<ServerMessage, SensorError>;

// Lifts a typed parse result into the message variant.
template <typename T>
Parsed lift(tl::expected<T, SensorError> result) {
  if (!result) {
    return tl::unexpected(std::move(result.error()));
  }
  return ServerMessage{std::move(*result)};
}

// `(init SIDE UNUM MODE)`, `(init ok)`, `(init SIDE ok)`.
Parsed parse_init(sexpr::Node message) {
  if (message.size() == 2 && message[1].is_symbol("ok")) {
    return CoachInitReply{std::nullopt};
  }
  auto side = message.size() >= 3 && message[1].is_symbol() ? side_from(message[1].text())
                                                             : std::nullopt;
  if (!side) {
    return fail("malformed init reply");
  }
  if (message.size() == 3 && message[2].is_symbol("ok")) {
    return CoachInitReply{side};
  }
  auto unum = int_at(message, 2);
  if (message.size() != 4 || !unum || !message[3].is_symbol()) {
    return fail("malformed init reply");
  }
  return PlayerInitReply{*side, *unum, std::string(message[3].text()),
                         play_mode_from_string(message[3].text())};
}

Parsed parse_reconnect(sexpr::Node message) {
  auto side = message.size() == 3 && message[1].is_symbol() ? side_from(message[1].text())
                                                             : std::nullopt;
  if (!side || !message[2].is_symbol()) {
    return fail("malformed reconnect reply");
  }
  return ReconnectReply{*side, std::string(message[2].text()),
                        play_mode_from_string(message[2].text())};
}

// `(ok|error|warning TOKEN ARGS…)`.
template <typename Reply>
Parsed parse_reply(sexpr::Node message) {
  if (message.size() < 2 || !message[1].is_symbol()) {
    return fail(fmt::format("malformed {} reply", message.head()));
  }
  Reply reply{std::string(message[1].text()), {}};
  for (std::size_t i = 2; i < message.size(); ++i) {
    reply.args.push_back(message[i].to_value());
  }
  return reply;
}

Parsed parse_change_player_type(sexpr::Node message) {
  if (message.size() == 4) {
    auto side = message[1].is_symbol() ? side_from(message[1].text()) : std::nullopt;
    auto unum = int_at(message, 2);
    if (!side || !unum || !message[3].is_symbol("goalie")) {
      return fail("malformed change_player_type");
    }
    return ChangePlayerType{side, *unum, std::nullopt, true};
  }
  auto unum = int_at(message, 1);
  if (!unum || message.size() > 3) {
    return fail("malformed change_player_type");
  }
  ChangePlayerType change{std::nullopt, *unum, std::nullopt, false};
  if (message.size() == 3) {
    change.type = int_at(message, 2);
    if (!change.type) {
      return fail("malformed change_player_type");
    }
  }
  return change;
}

Parsed parse_score(sexpr::Node message) {
  auto time = int_at(message, 1);
  auto our = int_at(message, 2);
  auto opp = int_at(message, 3);
  if (message.size() != 4 || !time || !our || !opp) {
    return fail("malformed score");
  }
  return Score{*time, *our, *opp};
}

Parsed parse_player_type(sexpr::Node message) {
  if (message.size() < 2 || message[1].head() != "id") {
    return fail("player_type without an id");
  }
  auto id = int_field(message[1]);
  if (!id) {
    return fail("player_type without an integer id");
  }
  return PlayerTypeMessage{*id, message.to_value()};
}

Parsed dispatch(sexpr::Node message) {
  const std::string_view head = message.head();
  if (head == "see") {
    return lift(parse_see(message));
  }
  if (head == "sense_body") {
    return lift(parse_sense_body(message));
  }
  if (head == "hear") {
    return lift(parse_hear(message));
  }
  if (head == "fullstate") {
    return lift(parse_fullstate(message));
  }
  if (head == "init") {
    return parse_init(message);
  }
  if (head == "reconnect") {
    return parse_reconnect(message);
  }
  if (head == "think") {
    return message.size() == 1 ? Parsed{Think{}} : fail("think takes no arguments");
  }
  if (head == "ok") {
    return parse_reply<Ok>(message);
  }
  if (head == "error") {
    return parse_reply<Error>(message);
  }
  if (head == "warning") {
    return parse_reply<Warning>(message);
  }
  if (head == "change_player_type") {
    return parse_change_player_type(message);
  }
  if (head == "score") {
    return parse_score(message);
  }
  if (head == "server_param") {
    return ServerParamMessage{message.to_value()};
  }
  if (head == "player_param") {
    return PlayerParamMessage{message.to_value()};
  }
  if (head == "player_type") {
    return parse_player_type(message);
  }
  return fail(fmt::format("unknown server message '{}'", head));
}

}  // namespace

tl::expected<ServerMessage, SensorError> parse_server_message(std::string_view text) {
  // Reused by every message this thread reads, so reading allocates nothing;
  // the typed message copies what it keeps out of the text.
  thread_local sexpr::Document document;
  auto message = document.read_one(text);
  if (!message) {
    return fail(fmt::format("unreadable at byte {}: {}", message.error().offset,
                            message.error().message));
  }
  if (!message->is_list() || message->head().empty()) {
    return fail("a server message is a list with a symbol head");
  }
  return dispatch(*message);
}

}  // namespace hamr::rcss::sensors
