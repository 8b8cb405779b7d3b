# The online coach's type rule; its session plays in the match runner's
# tests (tests/server/match), against hamr-sim.
hamr_add_test(agent_coach_test
  SOURCES type_assignment_test.cpp
  DEPS hamr::agent_coach)
