hamr_add_test(sim_log_test
  SOURCES
    game_log_test.cpp
    log_name_test.cpp
    show_test.cpp
    text_log_test.cpp
  DEPS hamr::sim_log)
