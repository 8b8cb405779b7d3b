# Unit tests of the monitor parser, the frame JSON and the UDP handshake
# (against a fake server port); against a real hamr-sim: the monitor and
# trainer clients and the check of a match's options; whole (short) matches run by the MatchRunner (label
# integration).

# hamr::test_server_match — FakeRcssPort, the stand-in server port.
hamr_add_library(test_server_match
  SOURCES fake_rcss_port.cpp
  DEPS Boost::boost)

hamr_add_test(server_match_test
  SOURCES
    frame_test.cpp
    monitor_parser_test.cpp
    datagram_handshake_client_test.cpp
  DEPS hamr::server_match hamr::test_server_match hamr::test_support)

# The replay reader over a game log our simulator's writer wrote.
hamr_add_test(server_match_replay_test
  SOURCES rcg_replay_test.cpp
  DEPS hamr::server_match hamr::sim_log)

hamr_add_test(server_match_clients_test
  SOURCES
    client_bench.cpp
    monitor_client_test.cpp
    server_option_check_test.cpp
    trainer_client_test.cpp
  DEPS hamr::server_match hamr::test_server_match hamr::test_support)
target_compile_definitions(server_match_clients_test PRIVATE
  HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
  HAMR_TEST_TEAM_PATH="$<TARGET_FILE:hamr-test-team>")
add_dependencies(server_match_clients_test hamr-sim hamr-test-team)

hamr_add_test(server_match_runner_test
  SOURCES
    match_registry_test.cpp
    match_runner_test.cpp
  DEPS hamr::server_match hamr::agent_coach hamr::test_support
  LABELS integration)
target_compile_definitions(server_match_runner_test PRIVATE
  HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
  HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>"
  HAMR_TEST_TEAM_PATH="$<TARGET_FILE:hamr-test-team>"
  HAMR_TEST_TEAM_START="${PROJECT_SOURCE_DIR}/tests/support/test_team_start.sh"
  HAMR_LOOPBACK_BIND_PATH="$<TARGET_FILE:hamr-loopback-bind>")
add_dependencies(server_match_runner_test hamr-sim hamr-agent hamr-test-team hamr-loopback-bind)
