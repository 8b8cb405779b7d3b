#include "rcss/commands/trainer_command.hpp"

#include <iterator>

#include <fmt/format.h>

#include "rcss/commands/scanner.hpp"

namespace hamr::rcss::commands {
namespace {

tl::unexpected<CommandError> trainer_error(const char* token, const Scanner& scanner) {
  return tl::unexpected(CommandError{token, scanner.offset()});
}

bool is_not_close(char c) { return c != ')'; }

// `%N[^ ()]`.
bool is_mode_char(char c) { return c != ' ' && c != '(' && c != ')'; }

// `" ( NAME %15[^ ()] ) "` with NAME already known: the on/off argument of
// eye and ear. Returns nothing unless the word is `on` or `off`.
std::optional<bool> on_off_argument(Scanner& scanner, std::string_view name) {
  if (!scanner.expect('(') || !scanner.expect_word(name)) {
    return std::nullopt;
  }
  scanner.skip_space();
  auto mode = scanner.scan_set(is_mode_char, 15);
  if (!mode || (*mode != "on" && *mode != "off")) {
    return std::nullopt;
  }
  return *mode == "on";
}

tl::expected<TrainerCommand, CommandError> parse_trainer_say(Scanner& scanner) {
  // `" ( %s %[-0-9a-zA-Z ().+*/?<>_]"`, then one trailing `)` chopped.
  scanner.expect('(');
  scanner.word(std::string_view::npos);
  scanner.skip_space();
  auto text = scanner.scan_set(is_say_char, std::string_view::npos);
  if (!text) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  std::string_view message = *text;
  if (message.ends_with(')')) {
    message.remove_suffix(1);
  }
  return TrainerSay{std::string(message)};
}

tl::expected<TrainerCommand, CommandError> parse_trainer_change_player_type(Scanner& scanner) {
  // `" ( change_player_type %127s %d %d ) "`.
  scanner.expect('(');
  scanner.expect_word("change_player_type");
  auto team = scanner.word(127);
  if (!team) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  auto unum = scanner.integer();
  if (!unum) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  auto type = scanner.integer();
  if (!type) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  return TrainerChangePlayerType{std::string(*team), *unum, *type};
}

tl::expected<TrainerCommand, CommandError> parse_disconnect_player(Scanner& scanner) {
  // `" ( disconnect_player %127s %d ) "`.
  scanner.expect('(');
  scanner.expect_word("disconnect_player");
  auto team = scanner.word(127);
  if (!team) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  auto unum = scanner.integer();
  if (!unum) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  return DisconnectPlayer{std::string(*team), *unum};
}

tl::expected<TrainerCommand, CommandError> parse_trainer_compression(Scanner& scanner) {
  scanner.expect('(');
  scanner.expect_word("compression");
  auto level = scanner.integer();
  if (!level || *level > 9) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  return Compression{*level};
}

void append_spaced_real(std::string& out, double value) {
  fmt::format_to(std::back_inserter(out), " {}", value);
}

// Appends ` X Y[ DIR[ VX VY]]`.
void append_move_numbers(std::string& out, double x, double y, const std::optional<double>& dir,
                         const std::optional<double>& vx, const std::optional<double>& vy) {
  append_spaced_real(out, x);
  append_spaced_real(out, y);
  if (dir || vx) {
    append_spaced_real(out, dir.value_or(0.0));
  }
  if (vx) {
    append_spaced_real(out, *vx);
    append_spaced_real(out, vy.value_or(0.0));
  }
  out += ')';
}

struct TrainerRenderer {
  std::string& out;

  void operator()(const Start&) { out += "(start)"; }
  void operator()(const ChangeMode& c) {
    out += "(change_mode ";
    out += rcss::to_string(c.mode);
    out += ')';
  }
  void operator()(const MoveBall& c) {
    out += "(move (ball)";
    append_move_numbers(out, c.x, c.y, c.direction, c.vx, c.vy);
  }
  void operator()(const MovePlayer& c) {
    fmt::format_to(std::back_inserter(out), "(move (player {} {})", c.team, c.unum);
    append_move_numbers(out, c.x, c.y, c.direction, c.vx, c.vy);
  }
  void operator()(const Look&) { out += "(look)"; }
  void operator()(const Eye& c) { out += c.on ? "(eye on)" : "(eye off)"; }
  void operator()(const TrainerEar& c) { out += c.on ? "(ear on)" : "(ear off)"; }
  void operator()(const TeamNames&) { out += "(team_names)"; }
  void operator()(const CheckBall&) { out += "(check_ball)"; }
  void operator()(const Recover&) { out += "(recover)"; }
  void operator()(const TrainerSay& c) {
    out += "(say ";
    out += c.message;
    out += ')';
  }
  void operator()(const TrainerChangePlayerType& c) {
    fmt::format_to(std::back_inserter(out), "(change_player_type {} {} {})", c.team, c.unum,
                   c.type);
  }
  void operator()(const DisconnectPlayer& c) {
    fmt::format_to(std::back_inserter(out), "(disconnect_player {} {})", c.team, c.unum);
  }
  void operator()(const Done&) { out += "(done)"; }
  void operator()(const Compression& c) {
    fmt::format_to(std::back_inserter(out), "(compression {})", c.level);
  }
};

}  // namespace

tl::expected<TrainerMove, CommandError> parse_trainer_move(std::string_view text) {
  Scanner scanner(trim_datagram(text));
  if (!scanner.expect('(') || !scanner.expect_word("move") || !scanner.expect('(')) {
    return trainer_error(kIllegalObjectForm, scanner);
  }
  scanner.skip_space();
  auto object = scanner.scan_set(is_not_close, 127);
  if (!object || !scanner.expect(')')) {
    return trainer_error(kIllegalObjectForm, scanner);
  }
  double numbers[5] = {};
  int count = 0;
  while (count < 5) {
    auto number = scanner.real();
    if (!number) {
      break;
    }
    numbers[count++] = *number;
  }
  if (count < 2) {
    return trainer_error(kIllegalObjectForm, scanner);
  }
  if (count == 4) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  const bool has_direction = count >= 3;
  const bool has_velocity = count == 5;
  if (*object == "ball") {
    MoveBall move{numbers[0], numbers[1], std::nullopt, std::nullopt, std::nullopt};
    if (has_direction) {
      move.direction = numbers[2];
    }
    if (has_velocity) {
      move.vx = numbers[3];
      move.vy = numbers[4];
    }
    return move;
  }
  // `(player %s %d)` on the object text with its parentheses.
  const std::string name = "(" + std::string(*object) + ")";
  Scanner player(name);
  if (!player.consume("(player")) {
    return trainer_error(kIllegalObjectForm, scanner);
  }
  auto team = player.word(std::string_view::npos);
  auto unum = player.integer();
  if (!team || !unum || *unum < 1 || *unum > 11) {
    return trainer_error(kIllegalObjectForm, scanner);
  }
  MovePlayer move{std::string(*team), *unum, numbers[0], numbers[1],
                  std::nullopt,       std::nullopt, std::nullopt};
  if (has_direction) {
    move.direction = numbers[2];
  }
  if (has_velocity) {
    move.vx = numbers[3];
    move.vy = numbers[4];
  }
  return move;
}

tl::expected<ChangeMode, CommandError> parse_change_mode(std::string_view text) {
  // `" ( change_mode %127[-0-9a-zA-Z.+*/?<>_] ) "`.
  Scanner scanner(trim_datagram(text));
  if (!scanner.expect('(') || !scanner.expect_word("change_mode")) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  scanner.skip_space();
  auto name = scanner.scan_set(is_command_char, 127);
  if (!name) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  auto mode = play_mode_from_string(*name);
  if (!mode || *mode == PlayMode::Null) {
    return trainer_error(kIllegalMode, scanner);
  }
  return ChangeMode{*mode};
}

tl::expected<TrainerCommand, CommandError> parse_trainer_command(std::string_view text) {
  text = trim_datagram(text);
  Scanner scanner(text);
  // `" ( %127[-0-9a-zA-Z.+*/?<>_] "`: the command name decides the rest.
  if (!scanner.expect('(')) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  scanner.skip_space();
  auto name = scanner.scan_set(is_command_char, 127);
  if (!name) {
    return trainer_error(kIllegalCommandForm, scanner);
  }
  const std::string_view command = *name;
  Scanner args(text);
  if (command == "start") {
    return Start{};
  }
  if (command == "change_mode") {
    return parse_change_mode(text).map([](ChangeMode mode) { return TrainerCommand{mode}; });
  }
  if (command == "move") {
    return parse_trainer_move(text).map([](TrainerMove move) {
      return std::visit([](auto&& m) { return TrainerCommand{std::move(m)}; }, std::move(move));
    });
  }
  if (command == "look") {
    return Look{};
  }
  if (command == "team_names") {
    return TeamNames{};
  }
  if (command == "recover") {
    return Recover{};
  }
  if (command == "check_ball") {
    return CheckBall{};
  }
  if (command == "say") {
    return parse_trainer_say(args);
  }
  if (command == "ear" || command == "eye") {
    auto on = on_off_argument(args, command);
    if (!on) {
      return trainer_error(kIllegalCommandForm, args);
    }
    return command == "ear" ? TrainerCommand{TrainerEar{*on}} : TrainerCommand{Eye{*on}};
  }
  if (command == "change_player_type") {
    return parse_trainer_change_player_type(args);
  }
  if (command == "disconnect_player") {
    return parse_disconnect_player(args);
  }
  if (command == "done") {
    return Done{};
  }
  if (command == "compression") {
    return parse_trainer_compression(args);
  }
  return trainer_error(kUnknownCommand, scanner);
}

std::string to_string(const TrainerCommand& command) {
  std::string out;
  std::visit(TrainerRenderer{out}, command);
  return out;
}

}  // namespace hamr::rcss::commands
