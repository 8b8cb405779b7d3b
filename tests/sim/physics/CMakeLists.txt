hamr_add_test(sim_physics_test
  SOURCES
    model_test.cpp
    simulator_test.cpp
    stamina_test.cpp
  DEPS hamr::sim_physics)
