hamr_add_test(rcss_commands_test
  SOURCES
    init_message_test.cpp
    player_command_test.cpp
  DEPS hamr::rcss_commands)
