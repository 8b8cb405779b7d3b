#include "rcss/commands/online_coach_command.hpp"

namespace hamr::rcss::commands {

tl::expected<OnlineCoachCommand, CommandError> parse_online_coach_command(std::string_view) {
  return tl::unexpected(CommandError{kUnknownCommand, 0});
}

std::string to_string(const OnlineCoachCommand&) { return {}; }

}  // namespace hamr::rcss::commands
