#include "rcss/commands/monitor_command.hpp"

#include <iterator>

#include <fmt/format.h>

#include "rcss/commands/scanner.hpp"

namespace hamr::rcss::commands {
namespace {

tl::unexpected<CommandError> monitor_error(const char* token, std::size_t offset) {
  return tl::unexpected(CommandError{token, offset});
}

// Reads `" ( NAME %d %d … ) "` with `count` integers into `out`.
bool integers(std::string_view text, std::string_view name, int* out, int count,
              std::size_t& offset) {
  Scanner scanner(text);
  if (!scanner.expect('(') || !scanner.expect_word(name)) {
    offset = scanner.offset();
    return false;
  }
  for (int i = 0; i < count; ++i) {
    auto value = scanner.integer();
    if (!value) {
      offset = scanner.offset();
      return false;
    }
    out[i] = *value;
  }
  return true;
}

tl::expected<MonitorCommand, CommandError> parse_dispcard(std::string_view text) {
  // `" ( dispcard %d %d %7[^)] ) "`.
  Scanner scanner(text);
  scanner.expect('(');
  scanner.expect_word("dispcard");
  auto side = scanner.integer();
  auto unum = side ? scanner.integer() : std::nullopt;
  if (!unum) {
    return monitor_error(kIllegalCommandForm, scanner.offset());
  }
  scanner.skip_space();
  auto card = scanner.scan_set([](char c) { return c != ')'; }, 7);
  if (!card || (*card != "yellow" && *card != "red")) {
    return monitor_error(kIllegalCommandForm, scanner.offset());
  }
  return DispCard{*side, *unum, *card == "yellow" ? Card::Yellow : Card::Red};
}

struct MonitorRenderer {
  std::string& out;

  void operator()(const DispStart&) { out += "(dispstart)"; }
  void operator()(const DispFoul& c) {
    fmt::format_to(std::back_inserter(out), "(dispfoul {} {} {})", c.x, c.y, c.side);
  }
  void operator()(const DispPlayer& c) {
    fmt::format_to(std::back_inserter(out), "(dispplayer {} {} {} {} {})", c.side, c.unum, c.x,
                   c.y, c.angle);
  }
  void operator()(const DispDiscard& c) {
    fmt::format_to(std::back_inserter(out), "(dispdiscard {} {})", c.side, c.unum);
  }
  void operator()(const DispCard& c) {
    fmt::format_to(std::back_inserter(out), "(dispcard {} {} {})", c.side, c.unum,
                   c.card == Card::Yellow ? "yellow" : "red");
  }
  void operator()(const DispBye&) { out += "(dispbye)"; }
  void operator()(const Compression& c) {
    fmt::format_to(std::back_inserter(out), "(compression {})", c.level);
  }
  template <typename T>
  void operator()(const T& trainer_command) {
    out += to_string(TrainerCommand{trainer_command});
  }
};

}  // namespace

tl::expected<MonitorCommand, CommandError> parse_monitor_command(std::string_view text) {
  text = trim_datagram(text);
  std::size_t offset = 0;
  if (text == "(dispbye)") {
    return DispBye{};
  }
  if (text == "(dispstart)") {
    return DispStart{};
  }
  if (text.starts_with("(dispplayer")) {
    int v[5] = {};
    if (!integers(text, "dispplayer", v, 5, offset)) {
      return monitor_error(kIllegalCommandForm, offset);
    }
    return DispPlayer{v[0], v[1], v[2], v[3], v[4]};
  }
  if (text.starts_with("(dispdiscard")) {
    int v[2] = {};
    if (!integers(text, "dispdiscard", v, 2, offset)) {
      return monitor_error(kIllegalCommandForm, offset);
    }
    return DispDiscard{v[0], v[1]};
  }
  if (text.starts_with("(compression")) {
    int v[1] = {};
    if (!integers(text, "compression", v, 1, offset) || v[0] > 9) {
      return monitor_error(kIllegalCommandForm, offset);
    }
    return Compression{v[0]};
  }
  if (text.starts_with("(dispfoul")) {
    int v[3] = {};
    if (!integers(text, "dispfoul", v, 3, offset)) {
      return monitor_error(kIllegalCommandForm, offset);
    }
    return DispFoul{v[0], v[1], v[2]};
  }
  if (text.starts_with("(dispcard")) {
    return parse_dispcard(text);
  }
  // The trainer-style commands (rcssserver honours them in coach mode only).
  if (text.starts_with("(start)")) {
    return Start{};
  }
  if (text.starts_with("(change_mode")) {
    return parse_change_mode(text).map([](ChangeMode mode) { return MonitorCommand{mode}; });
  }
  if (text.starts_with("(move")) {
    return parse_trainer_move(text).map([](TrainerMove move) {
      return std::visit([](auto&& m) { return MonitorCommand{std::move(m)}; }, std::move(move));
    });
  }
  if (text.starts_with("(recover")) {
    return Recover{};
  }
  if (text.starts_with("(check_ball")) {
    return CheckBall{};
  }
  return monitor_error(kIllegalCommandForm, 0);
}

std::string to_string(const MonitorCommand& command) {
  std::string out;
  std::visit(MonitorRenderer{out}, command);
  return out;
}

}  // namespace hamr::rcss::commands
