hamr_add_test(agent_sequencer_test
  SOURCES
    formation_test.cpp
    play_test.cpp
    play_type_test.cpp
    replan_reason_test.cpp
    sequencer_test.cpp
    set_play_defence_test.cpp
  DEPS hamr::agent_sequencer)

hamr_add_test(agent_sequencer_sim_test
  SOURCES goalie_sim_test.cpp sequencer_sim_test.cpp skills_sim_test.cpp
  DEPS hamr::agent_deliberator hamr::agent_sequencer hamr::sim_physics hamr::sim_sensors
  LABELS integration)
