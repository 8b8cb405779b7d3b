#include "rcss/commands/monitor_command.hpp"

namespace hamr::rcss::commands {

tl::expected<MonitorCommand, CommandError> parse_monitor_command(std::string_view) {
  return tl::unexpected(CommandError{kUnknownCommand, 0});
}

std::string to_string(const MonitorCommand&) { return {}; }

}  // namespace hamr::rcss::commands
