#include "rcss/commands/player_command.hpp"

namespace hamr::rcss::commands {

PlayerCommandParse parse_player_commands(std::string_view) {
  return {{}, CommandError{kIllegalCommandForm, 0}};
}

std::string to_string(const PlayerCommand&) { return {}; }

}  // namespace hamr::rcss::commands
