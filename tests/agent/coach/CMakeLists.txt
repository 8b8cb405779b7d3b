# The online coach's type rule, and its session over the local transport
# against a fake server; over UDP it plays in the match runner's tests
# (tests/server/match), against hamr-sim.
hamr_add_test(agent_coach_test
  SOURCES online_coach_test.cpp type_assignment_test.cpp
  DEPS hamr::agent_coach Threads::Threads)
