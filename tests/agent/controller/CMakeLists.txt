hamr_add_test(agent_controller_test
  SOURCES
    action_test.cpp
    arbiters/command_fusion_test.cpp
    arbiters/highest_utility_test.cpp
    arbiters/priority_test.cpp
    arbiters/utility_fusion_test.cpp
    behavior_set_test.cpp
    behavior_test.cpp
    composite_test.cpp
  DEPS hamr::agent_controller)
