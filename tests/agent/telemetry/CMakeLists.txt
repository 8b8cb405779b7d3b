hamr_add_test(agent_telemetry_test
  SOURCES
    control_message_test.cpp
    control_reader_test.cpp
    event_fields_test.cpp
    flush_policy_test.cpp
    telemetry_pipe_test.cpp
    telemetry_test.cpp
  DEPS hamr::agent_telemetry)
