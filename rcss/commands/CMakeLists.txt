# hamr::rcss_commands — typed client→server commands (player, init, trainer,
# online coach, monitor) with rcssserver-exact parsers and canonical text.
hamr_add_library(rcss_commands
  SOURCES
    init_message.cpp
    monitor_command.cpp
    online_coach_command.cpp
    player_command.cpp
    scanner.cpp
    trainer_command.cpp
    view_mode.cpp
  DEPS hamr::rcss_core fmt::fmt)
