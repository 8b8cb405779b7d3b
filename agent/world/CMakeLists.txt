# hamr::agent_world — the State layer: the world view behaviors and utilities read.
hamr_add_library(agent_world
  SOURCES
    high_level_state.cpp
    world_state.cpp
  DEPS hamr::rcss_core hamr::rcss_commands Eigen3::Eigen)
