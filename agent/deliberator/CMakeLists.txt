# hamr::agent_deliberator — the Deliberator layer: gen_play() and the
# decomposition of injected team goals into tasks.
hamr_add_library(agent_deliberator
  SOURCES deliberator.cpp
  DEPS hamr::agent_sequencer hamr::agent_behaviors hamr::agent_coordinator hamr::agent_world
       hamr::rcss_geometry Eigen3::Eigen)
