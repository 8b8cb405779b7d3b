# hamr::sim_clock — when the simulator steps: real-time and synchronous clocks.
hamr_add_library(sim_clock
  SOURCES
    realtime_clock.cpp
    synchronous_clock.cpp)
