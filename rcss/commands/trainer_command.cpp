#include "rcss/commands/trainer_command.hpp"

namespace hamr::rcss::commands {

tl::expected<TrainerCommand, CommandError> parse_trainer_command(std::string_view) {
  return tl::unexpected(CommandError{kUnknownCommand, 0});
}

std::string to_string(const TrainerCommand&) { return {}; }

}  // namespace hamr::rcss::commands
