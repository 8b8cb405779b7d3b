hamr_add_test(agent_world_test
  SOURCES world_state_test.cpp
  DEPS hamr::agent_world)
