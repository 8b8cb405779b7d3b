#include "rcss/commands/init_message.hpp"

#include "rcss/commands/scanner.hpp"

namespace hamr::rcss::commands {
namespace {

// After a scanned field, rcssserver accepts only `(`, `)` or space.
bool is_field_end(char c) { return c == '(' || c == ')' || is_c_space(c); }

tl::unexpected<CommandError> init_error(const char* token, const Scanner& scanner) {
  return tl::unexpected(CommandError{token, scanner.offset()});
}

// `" ( version %lf ) %n "`: the option at the scanner's `(`.
std::optional<double> version_option(Scanner& scanner) {
  if (!scanner.expect('(') || !scanner.expect_word("version")) {
    return std::nullopt;
  }
  auto version = scanner.real();
  if (!version || !scanner.expect(')')) {
    return std::nullopt;
  }
  scanner.skip_space();
  return version;
}

// Stadium::parsePlayerInit for `(init …)`; the scanner is at the start.
tl::expected<PlayerPortInit, CommandError> parse_player_init(Scanner& scanner) {
  PlayerInit init;
  scanner.expect('(');
  scanner.expect_word("init");
  scanner.skip_space();
  auto team = scanner.scan_set(is_team_char, kMaxTeamNameLength);
  if (!team) {
    return init_error(kIllegalTeamname, scanner);
  }
  init.team = std::string(*team);
  scanner.skip_space();
  if (!is_field_end(scanner.peek())) {
    return init_error(kIllegalTeamnameOrTooLong, scanner);
  }
  scanner.skip_to('(');
  while (!scanner.at_end() && scanner.peek() != ')') {
    if (scanner.rest().starts_with("(version ")) {
      auto version = version_option(scanner);
      if (!version) {
        return init_error(kIllegalCommandForm, scanner);
      }
      init.version = *version;
    } else if (scanner.consume("(goalie)")) {
      init.goalie = true;
    } else {
      return init_error(kIllegalCommandForm, scanner);
    }
    // The end of the text here is an error too: the closing `)` is missing.
    if (!is_field_end(scanner.peek())) {
      return init_error(kIllegalCommandForm, scanner);
    }
    scanner.skip_space();
  }
  return init;
}

// Stadium::parsePlayerInit for `(reconnect …)`: `" ( reconnect %127s %d ) "`.
tl::expected<PlayerPortInit, CommandError> parse_reconnect(Scanner& scanner) {
  scanner.expect('(');
  scanner.expect_word("reconnect");
  auto team = scanner.word(127);
  if (!team) {
    return init_error(kIllegalCommandForm, scanner);
  }
  auto unum = scanner.integer();
  if (!unum) {
    return init_error(kIllegalCommandForm, scanner);
  }
  return PlayerReconnect{std::string(*team), *unum};
}

// Stadium::parseMonitorInit: `(dispinit)…` or `" ( dispinit version %lf"`.
std::optional<MonitorInit> parse_monitor_init(std::string_view text) {
  if (text.starts_with("(dispinit)")) {
    return MonitorInit{1.0};
  }
  Scanner scanner(text);
  if (!scanner.expect('(') || !scanner.expect_word("dispinit") ||
      !scanner.expect_word("version")) {
    return std::nullopt;
  }
  auto version = scanner.real();
  if (!version) {
    return std::nullopt;
  }
  return MonitorInit{*version};
}

}  // namespace

bool is_valid_team_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxTeamNameLength) {
    return false;
  }
  for (const char c : name) {
    if (!is_team_char(c)) {
      return false;
    }
  }
  return true;
}

tl::expected<PlayerPortInit, CommandError> parse_player_port_init(std::string_view text) {
  text = trim_datagram(text, true);
  if (auto monitor = parse_monitor_init(text)) {
    return *monitor;
  }
  Scanner scanner(text);
  if (text.starts_with("(init ")) {
    return parse_player_init(scanner);
  }
  if (text.starts_with("(reconnect ")) {
    return parse_reconnect(scanner);
  }
  return init_error(kUnknownCommand, scanner);
}

tl::expected<std::optional<TrainerInit>, CommandError> parse_trainer_init(std::string_view text) {
  text = trim_datagram(text, true);
  Scanner scanner(text);
  if (!scanner.expect('(')) {
    return init_error(kIllegalCommandForm, scanner);
  }
  scanner.skip_space();
  auto command = scanner.scan_set(is_command_char, 127);
  if (!command) {
    return init_error(kIllegalCommandForm, scanner);
  }
  if (*command != "init") {
    return std::optional<TrainerInit>{};
  }
  // `" ( init ( version %lf ) ) "` must not hit the end of the text before
  // the number (sscanf returns EOF then); a mismatch merely leaves the
  // default version.
  TrainerInit init;
  scanner.skip_space();
  if (scanner.at_end()) {
    return init_error(kIllegalCommandForm, scanner);
  }
  if (scanner.consume("(")) {
    scanner.skip_space();
    const std::string_view keyword = "version";
    const std::string_view rest = scanner.rest();
    if (rest.size() < keyword.size() && keyword.starts_with(rest)) {
      return init_error(kIllegalCommandForm, scanner);
    }
    if (scanner.consume(keyword)) {
      scanner.skip_space();
      if (scanner.at_end()) {
        return init_error(kIllegalCommandForm, scanner);
      }
      if (auto version = scanner.real()) {
        init.version = *version;
      }
    }
  }
  if (init.version < 1.0) {
    return init_error(kIllegalCommandForm, scanner);
  }
  return std::optional<TrainerInit>{init};
}

tl::expected<OnlineCoachInit, CommandError> parse_online_coach_init(std::string_view text) {
  text = trim_datagram(text, true);
  Scanner scanner(text);
  if (!text.starts_with("(init")) {
    return init_error(kIllegalCommandForm, scanner);
  }
  scanner.expect('(');
  scanner.expect_word("init");
  scanner.skip_space();
  OnlineCoachInit init;
  auto team = scanner.scan_set(is_team_char, kMaxTeamNameLength);
  if (!team) {
    return init_error(kIllegalCommandForm, scanner);
  }
  init.team = std::string(*team);
  scanner.skip_space();
  // rcssserver reads a coach name whenever no `(` follows the team name, so
  // `(init TEAM)` fails for want of one.
  if (scanner.peek() != '(') {
    auto coach = scanner.scan_set(is_team_char, 127);
    if (!coach) {
      return init_error(kIllegalCommandForm, scanner);
    }
    init.coach_name = std::string(*coach);
    scanner.skip_space();
    if (!is_field_end(scanner.peek())) {
      return init_error(kIllegalCoachnameOrTooLong, scanner);
    }
  }
  scanner.skip_to('(');
  if (scanner.rest().starts_with("(version")) {
    auto version = version_option(scanner);
    if (!version) {
      return init_error(kIllegalCommandForm, scanner);
    }
    if (!is_field_end(scanner.peek()) || *version < 5.0) {
      return init_error(kIllegalClientVersion, scanner);
    }
    init.version = *version;
  }
  return init;
}

}  // namespace hamr::rcss::commands
