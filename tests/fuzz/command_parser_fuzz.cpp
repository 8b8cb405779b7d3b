// Fuzzes the client→server command parsers: no input may crash, leak or hang
// them; an error points inside the text; every player command parsed renders
// back to text that parses to the same command.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rcss/commands/init_message.hpp"
#include "rcss/commands/monitor_command.hpp"
#include "rcss/commands/online_coach_command.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/commands/trainer_command.hpp"

namespace {

using namespace hamr::rcss::commands;

// True when every number in `command` is finite (infinities, from atof-like
// overflow, have no text form that reads back).
bool is_finite(const PlayerCommand& command) {
  const std::string text = to_string(command);
  return text.find("inf") == std::string::npos && text.find("nan") == std::string::npos;
}

template <typename Result>
void check_error_offset(const Result& result, std::size_t size) {
  if (!result && result.error().offset > size) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = parse_player_commands(text);
  if (parsed.error && parsed.error->offset > size) {
    std::abort();
  }
  for (const auto& command : parsed.commands) {
    if (!is_finite(command)) {
      continue;
    }
    const auto again = parse_player_commands(to_string(command));
    if (again.error || again.commands.size() != 1 || !(again.commands.front() == command)) {
      std::abort();
    }
  }
  check_error_offset(parse_player_port_init(text), size);
  check_error_offset(parse_trainer_init(text), size);
  check_error_offset(parse_online_coach_init(text), size);
  check_error_offset(parse_trainer_command(text), size);
  check_error_offset(parse_online_coach_command(text), size);
  check_error_offset(parse_monitor_command(text), size);
  return 0;
}
