hamr_add_test(sim_match_test
  SOURCES
    match_result_test.cpp
    options_test.cpp
    server_test.cpp
  DEPS hamr::sim_match hamr::test_support)
