hamr_add_test(sim_referee_test
  SOURCES
    pitch_areas_test.cpp
    referee_test.cpp
    rules/back_pass_rule_test.cpp
    rules/ball_stuck_rule_test.cpp
    rules/catch_rule_test.cpp
    rules/foul_rule_test.cpp
    rules/free_kick_fault_rule_test.cpp
    rules/goal_rule_test.cpp
    rules/kick_off_rule_test.cpp
    rules/offside_rule_test.cpp
    rules/out_of_bounds_rule_test.cpp
    rules/play_on_rule_test.cpp
    rules/set_play_clearance_rule_test.cpp
    rules/set_play_timeout_rule_test.cpp
    rules/time_rule_test.cpp
  DEPS hamr::sim_physics)
