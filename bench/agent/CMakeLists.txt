hamr_add_benchmark(agent_decision_bench
  SOURCES decision_bench.cpp
  DEPS hamr::agent_robot)

# Auction agreement at the default hearing range: a whole match of 11
# hamr-agent robots on hamr-sim with 20 injected tasks (the match comes from
# the test support library, so it is built only with the tests).
if(TARGET hamr::test_agent_match)
  hamr_add_benchmark(agent_auction_agreement_bench
    SOURCES auction_agreement_bench.cpp
    DEPS hamr::test_agent_match hamr::server_store fmt::fmt)
  target_compile_definitions(agent_auction_agreement_bench PRIVATE
    HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
    HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>"
    HAMR_TEST_TEAM_PATH="$<TARGET_FILE:hamr-test-team>")
  add_dependencies(agent_auction_agreement_bench hamr-sim hamr-agent hamr-test-team)
endif()

# A robot's senses per cycle: see and sense_body decoding, the world model's
# update and export, the high-level analysis with every player known.
hamr_add_benchmark(agent_world_bench
  SOURCES world_bench.cpp
  DEPS hamr::agent_world hamr::rcss_sensors)
