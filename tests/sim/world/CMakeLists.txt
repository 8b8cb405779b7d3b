hamr_add_test(sim_world_test
  SOURCES
    world_factory_test.cpp
  DEPS hamr::sim_world)
