hamr_add_test(agent_robot_test
  SOURCES
    architecture_test.cpp
    lma_layers_test.cpp
    reactive_layers_test.cpp
    robot_loop_test.cpp
    robot_test.cpp
    set_play_rules_test.cpp
    side_mirror_test.cpp
    view_width_test.cpp
  DEPS hamr::agent_robot hamr::sim_physics hamr::sim_sensors hamr::sim_world hamr::rcss_sensors
       Threads::Threads)
target_compile_definitions(agent_robot_test PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
