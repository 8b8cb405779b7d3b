hamr_add_test(agent_robot_test
  SOURCES
    robot_loop_test.cpp
    robot_test.cpp
  DEPS hamr::agent_robot Threads::Threads)
