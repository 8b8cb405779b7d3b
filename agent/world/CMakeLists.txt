# hamr::agent_world — the State layer: the world model fed with the server's
# messages, self-localisation, the high-level world model and the WorldState
# value behaviors and utilities read.
hamr_add_library(agent_world
  SOURCES
    high_level_state.cpp
    high_level_world_model.cpp
    localizer.cpp
    world_model.cpp
    world_state.cpp
  DEPS
    hamr::rcss_core hamr::rcss_commands hamr::rcss_params hamr::rcss_sensors
    hamr::rcss_geometry Eigen3::Eigen)
