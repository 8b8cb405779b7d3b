hamr_add_test(rcss_commands_test
  SOURCES
    player_command_test.cpp
  DEPS hamr::rcss_commands)
