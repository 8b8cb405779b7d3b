hamr_add_test(sim_clock_test
  SOURCES
    realtime_clock_test.cpp
    synchronous_clock_test.cpp
  DEPS hamr::sim_clock)
