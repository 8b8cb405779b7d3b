hamr_add_test(agent_deliberator_test
  SOURCES deliberator_test.cpp
  DEPS hamr::agent_deliberator)
