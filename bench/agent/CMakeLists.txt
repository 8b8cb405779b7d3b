hamr_add_benchmark(agent_decision_bench
  SOURCES decision_bench.cpp
  DEPS hamr::agent_robot)
