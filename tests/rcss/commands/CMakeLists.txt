hamr_add_test(rcss_commands_test
  SOURCES
    init_message_test.cpp
    monitor_command_test.cpp
    online_coach_command_test.cpp
    player_command_test.cpp
    trainer_command_test.cpp
    view_mode_test.cpp
  DEPS hamr::rcss_commands)
