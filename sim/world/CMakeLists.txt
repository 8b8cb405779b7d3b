# hamr::sim_world — the plain state of a match (ball, players, teams) and the
# helpers that create it and (dis)connect players.
hamr_add_library(sim_world
  SOURCES
    world_factory.cpp
  DEPS hamr::rcss_core hamr::rcss_params hamr::rcss_geometry Eigen3::Eigen)
