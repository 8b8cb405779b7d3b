hamr_add_test(agent_world_test
  SOURCES
    high_level_world_model_test.cpp
    localizer_test.cpp
    world_model_sim_test.cpp
    world_model_test.cpp
    world_state_test.cpp
  DEPS hamr::agent_world hamr::sim_physics hamr::sim_sensors hamr::sim_world hamr::rcss_sensors)
