# hamr::sim_referee — the referee of hamr-sim: one rule per file in rules/,
# run in a fixed order by Referee, announcing through RefereeListener.
hamr_add_library(sim_referee
  SOURCES
    foul_judge.cpp
    pitch_areas.cpp
    referee.cpp
    rules/back_pass_rule.cpp
    rules/ball_stuck_rule.cpp
    rules/catch_rule.cpp
    rules/foul_rule.cpp
    rules/free_kick_fault_rule.cpp
    rules/goal_rule.cpp
    rules/illegal_defense_rule.cpp
    rules/kick_off_rule.cpp
    rules/offside_rule.cpp
    rules/out_of_bounds_rule.cpp
    rules/penalty_rule.cpp
    rules/play_on_rule.cpp
    rules/set_play_clearance_rule.cpp
    rules/set_play_timeout_rule.cpp
    rules/time_rule.cpp
  DEPS hamr::sim_world fmt::fmt)
