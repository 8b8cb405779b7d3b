# The simulation step alone: 22 in-process scripted players, no I/O.
hamr_add_benchmark(step_bench
  SOURCES step_bench.cpp
  DEPS hamr::sim_physics)
