# hamr::agent_world — the minimal world view behaviors and utilities read.
hamr_add_library(agent_world
  SOURCES world_state.cpp
  DEPS hamr::rcss_core Eigen3::Eigen)
