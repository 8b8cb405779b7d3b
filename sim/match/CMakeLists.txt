# hamr::sim_match — the hamr-sim server: options, client sessions and the
# match loop that ties net, clock, physics, referee, sensors and logs
# together; main.cpp is the thin hamr-sim program. The other simulator
# libraries are linked as they exist, so this file configures while they
# are still being written.
hamr_add_library(sim_match
  SOURCES
    match_result.cpp
    options.cpp
    server.cpp
  DEPS
    hamr::sim_net hamr::sim_clock hamr::rcss_params hamr::rcss_core
    $<TARGET_NAME_IF_EXISTS:hamr_sim_world> $<TARGET_NAME_IF_EXISTS:hamr_sim_physics>
    $<TARGET_NAME_IF_EXISTS:hamr_sim_referee> $<TARGET_NAME_IF_EXISTS:hamr_sim_sensors>
    $<TARGET_NAME_IF_EXISTS:hamr_sim_log> $<TARGET_NAME_IF_EXISTS:hamr_rcss_commands>
    $<TARGET_NAME_IF_EXISTS:hamr_rcss_geometry>
    Boost::boost Threads::Threads fmt::fmt)

hamr_add_executable(hamr-sim
  SOURCES main.cpp
  DEPS hamr::sim_match)
