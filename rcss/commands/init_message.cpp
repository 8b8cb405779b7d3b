#include "rcss/commands/init_message.hpp"

namespace hamr::rcss::commands {

bool is_valid_team_name(std::string_view) { return false; }

tl::expected<PlayerPortInit, CommandError> parse_player_port_init(std::string_view) {
  return tl::unexpected(CommandError{kUnknownCommand, 0});
}

tl::expected<std::optional<TrainerInit>, CommandError> parse_trainer_init(std::string_view) {
  return tl::unexpected(CommandError{kIllegalCommandForm, 0});
}

tl::expected<OnlineCoachInit, CommandError> parse_online_coach_init(std::string_view) {
  return tl::unexpected(CommandError{kIllegalCommandForm, 0});
}

}  // namespace hamr::rcss::commands
