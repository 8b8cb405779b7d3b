# hamr::agent_controller — the Controller layer: the Unified Behavior
# Framework (behaviors, composites, arbiters) and the actions it produces.
hamr_add_library(agent_controller
  SOURCES
    action.cpp
    arbiters/command_fusion.cpp
    arbiters/highest_utility.cpp
    arbiters/priority.cpp
    arbiters/utility_fusion.cpp
    behavior.cpp
    behavior_set.cpp
    channel.cpp
    composite.cpp
  DEPS hamr::agent_world hamr::rcss_commands hamr::rcss_core)
