# hamr::sim_sensors — what hamr-sim sends to players and coaches: see,
# sense_body, fullstate, hear and the coach visuals.
hamr_add_library(sim_sensors
  SOURCES
    audio.cpp
    coach_visual.cpp
    fullstate.cpp
    see_schedule.cpp
    sense_body.cpp
    text_format.cpp
    visual.cpp
  DEPS hamr::rcss_core hamr::rcss_params hamr::rcss_geometry Eigen3::Eigen fmt::fmt)
