# hamr::sim_physics — the simulation core without I/O: command effects, the
# per-cycle step, stamina and collisions (Simulator), driving the referee.
hamr_add_library(sim_physics
  SOURCES
    model.cpp
    simulator.cpp
    simulator_commands.cpp
    stamina.cpp
  DEPS hamr::sim_world hamr::sim_referee)
