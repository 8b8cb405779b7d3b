# hamr::agent_sequencer — the Sequencer layer: plays, formations, the
# per-cycle candidate behaviors (run_play) and the replanning triggers.
hamr_add_library(agent_sequencer
  SOURCES
    behavior_set_kind.cpp
    formation.cpp
    play.cpp
    play_type.cpp
    replan_reason.cpp
    sequencer.cpp
    set_play_defence.cpp
  DEPS hamr::agent_behaviors hamr::agent_controller hamr::agent_coordinator hamr::agent_world
       hamr::rcss_geometry hamr::rcss_core Eigen3::Eigen)
