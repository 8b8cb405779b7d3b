hamr_add_test(agent_coordinator_test
  SOURCES
    message_codec_test.cpp
  DEPS hamr::agent_coordinator)
