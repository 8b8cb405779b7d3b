hamr_add_test(agent_sequencer_test
  SOURCES
    formation_test.cpp
    play_test.cpp
    play_type_test.cpp
    replan_reason_test.cpp
    sequencer_test.cpp
  DEPS hamr::agent_sequencer)
