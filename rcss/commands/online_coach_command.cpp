#include "rcss/commands/online_coach_command.hpp"

#include <array>
#include <iterator>

#include <fmt/format.h>

#include "rcss/commands/scanner.hpp"
#include "rcss/sexpr/reader.hpp"
#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::commands {
namespace {

tl::unexpected<CommandError> coach_error(const char* token, std::size_t offset) {
  return tl::unexpected(CommandError{token, offset});
}

// The message kinds of the standard coach language.
constexpr std::array<std::string_view, 7> kClangHeads = {
    "freeform", "info", "advice", "define", "meta", "rule", "delete"};

// `(say CLANG)`: the datagram must be one expression whose second item is a
// CLANG message; a freeform message carries exactly one string.
tl::expected<OnlineCoachCommand, CommandError> parse_coach_say(std::string_view text) {
  auto value = sexpr::read_one(text);
  if (!value || value->size() != 2 || !(*value)[1].is_list()) {
    return coach_error(kCouldNotParseSay, 0);
  }
  const sexpr::Value& message = (*value)[1];
  const std::string_view head = message.head();
  bool known = false;
  for (const std::string_view clang_head : kClangHeads) {
    known = known || head == clang_head;
  }
  if (!known || message.size() < 2 ||
      (head == "freeform" && (message.size() != 2 || !message[1].is_string()))) {
    return coach_error(kCouldNotParseSay, 0);
  }
  return CoachSay{message};
}

tl::expected<OnlineCoachCommand, CommandError> parse_coach_change_player_type(Scanner& scanner) {
  // `" ( change_player_type %d %d )"`, else `%d %15[^ ( )]` starting with
  // "goalie".
  scanner.expect('(');
  scanner.expect_word("change_player_type");
  auto unum = scanner.integer();
  if (!unum) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  if (auto type = scanner.integer()) {
    return CoachChangePlayerType{*unum, *type};
  }
  scanner.skip_space();
  auto word = scanner.scan_set([](char c) { return c != ' ' && c != '(' && c != ')'; }, 15);
  if (!word || !word->starts_with("goalie")) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  return CoachChangePlayerType{*unum, std::nullopt};
}

tl::expected<OnlineCoachCommand, CommandError> parse_coach_eye(Scanner& scanner) {
  scanner.expect('(');
  scanner.expect_word("eye");
  scanner.skip_space();
  auto mode = scanner.scan_set([](char c) { return c != ' ' && c != '(' && c != ')'; }, 15);
  if (!mode || (*mode != "on" && *mode != "off")) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  return Eye{*mode == "on"};
}

tl::expected<OnlineCoachCommand, CommandError> parse_coach_compression(Scanner& scanner) {
  scanner.expect('(');
  scanner.expect_word("compression");
  auto level = scanner.integer();
  if (!level || *level > 9) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  return Compression{*level};
}

// `(team_graphic (X Y "XPM LINE" …))`; X and Y as `%u`.
tl::expected<OnlineCoachCommand, CommandError> parse_team_graphic(std::string_view text) {
  Scanner scanner(text);
  scanner.expect('(');
  scanner.expect_word("team_graphic");
  if (!scanner.expect('(')) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  auto x = scanner.integer();
  auto y = x ? scanner.integer() : std::nullopt;
  if (!x || !y || *x < 0 || *y < 0) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  auto value = sexpr::read_one(text);
  if (!value || value->size() != 2 || !(*value)[1].is_list() || (*value)[1].size() < 3) {
    return coach_error(kInvalidXpmData, scanner.offset());
  }
  TeamGraphic graphic{static_cast<unsigned>(*x), static_cast<unsigned>(*y), {}};
  const sexpr::Value& tile = (*value)[1];
  for (std::size_t i = 2; i < tile.size(); ++i) {
    if (!tile[i].is_string()) {
      return coach_error(kInvalidXpmData, scanner.offset());
    }
    graphic.xpm.push_back(tile[i].text());
  }
  return graphic;
}

struct CoachRenderer {
  std::string& out;

  void operator()(const Look&) { out += "(look)"; }
  void operator()(const CheckBall&) { out += "(check_ball)"; }
  void operator()(const TeamNames&) { out += "(team_names)"; }
  void operator()(const Eye& c) { out += c.on ? "(eye on)" : "(eye off)"; }
  void operator()(const CoachSay& c) {
    out += "(say ";
    sexpr::write_to(out, c.message);
    out += ')';
  }
  void operator()(const CoachChangePlayerType& c) {
    if (c.type) {
      fmt::format_to(std::back_inserter(out), "(change_player_type {} {})", c.unum, *c.type);
    } else {
      fmt::format_to(std::back_inserter(out), "(change_player_type {} goalie)", c.unum);
    }
  }
  void operator()(const TeamGraphic& c) {
    fmt::format_to(std::back_inserter(out), "(team_graphic ({} {}", c.x, c.y);
    for (const auto& line : c.xpm) {
      out += " \"";
      out += line;
      out += '"';
    }
    out += "))";
  }
  void operator()(const Compression& c) {
    fmt::format_to(std::back_inserter(out), "(compression {})", c.level);
  }
  void operator()(const Done&) { out += "(done)"; }
  void operator()(const Bye&) { out += "(bye)"; }
};

}  // namespace

tl::expected<OnlineCoachCommand, CommandError> parse_online_coach_command(
    std::string_view text) {
  text = trim_datagram(text);
  Scanner scanner(text);
  if (!scanner.expect('(')) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  scanner.skip_space();
  auto name = scanner.scan_set(is_command_char, 127);
  if (!name) {
    return coach_error(kIllegalCommandForm, scanner.offset());
  }
  const std::string_view command = *name;
  Scanner args(text);
  if (command == "check_ball") {
    return CheckBall{};
  }
  if (command == "look") {
    return Look{};
  }
  if (command == "team_names") {
    return TeamNames{};
  }
  if (command == "say") {
    return parse_coach_say(text);
  }
  if (command == "bye") {
    return Bye{};
  }
  if (command == "eye") {
    return parse_coach_eye(args);
  }
  if (command == "change_player_type") {
    return parse_coach_change_player_type(args);
  }
  if (command == "done") {
    return Done{};
  }
  if (command == "compression") {
    return parse_coach_compression(args);
  }
  if (command == "team_graphic") {
    return parse_team_graphic(text);
  }
  return coach_error(kUnknownCommand, scanner.offset());
}

std::string to_string(const OnlineCoachCommand& command) {
  std::string out;
  std::visit(CoachRenderer{out}, command);
  return out;
}

}  // namespace hamr::rcss::commands
