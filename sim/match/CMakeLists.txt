# hamr::sim_match — the hamr-sim server: options, client sessions and the
# match loop that ties net, clock, physics, referee, sensors and logs
# together; main.cpp is the thin hamr-sim program.
hamr_add_library(sim_match
  SOURCES
    match_result.cpp
    options.cpp
    server.cpp
  DEPS
    hamr::sim_net hamr::sim_clock hamr::sim_world hamr::sim_physics hamr::sim_referee
    hamr::sim_sensors hamr::sim_log hamr::rcss_commands hamr::rcss_params
    hamr::rcss_geometry hamr::rcss_core Boost::boost Threads::Threads fmt::fmt)

hamr_add_executable(hamr-sim
  SOURCES main.cpp
  DEPS hamr::sim_match)
