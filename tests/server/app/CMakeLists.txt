# The MatchRecorder over an in-memory store; whole-manager tests (label
# "integration"): a real hamr-manager process running small synchronous
# matches of hamr-sim and hamr-agent robots.
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLiteCpp REQUIRED)

hamr_add_test(server_app_recorder_test
  SOURCES match_recorder_test.cpp
  DEPS hamr::server_app nlohmann_json::nlohmann_json)

hamr_add_test(server_app_options_test
  SOURCES app_options_test.cpp
  DEPS hamr::server_app)

hamr_add_test(server_app_test
  SOURCES manager_test.cpp
  DEPS hamr::test_support hamr::test_http nlohmann_json::nlohmann_json SQLiteCpp
  LABELS integration)
target_compile_definitions(server_app_test PRIVATE
  HAMR_MANAGER_PATH="$<TARGET_FILE:hamr-manager>"
  HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
  HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>"
  HAMR_TEST_TEAM_PATH="$<TARGET_FILE:hamr-test-team>"
  HAMR_TEST_TEAM_START="${PROJECT_SOURCE_DIR}/tests/support/test_team_start.sh")
add_dependencies(server_app_test hamr-manager hamr-sim hamr-agent hamr-test-team)

hamr_add_test(server_app_run_shard_options_test
  SOURCES run_shard_options_test.cpp
  DEPS hamr::server_app)

hamr_add_test(server_app_token_test
  SOURCES token_test.cpp
  DEPS hamr::server_app)

# Experiments on a real hamr-manager: lifecycle, resume after SIGKILL, stop,
# bad plans (small 3-v-3 synchronous games).
hamr_add_test(server_app_experiment_test
  SOURCES experiment_test.cpp
  DEPS hamr::test_support hamr::test_http nlohmann_json::nlohmann_json SQLiteCpp
  LABELS integration)
target_compile_definitions(server_app_experiment_test PRIVATE
  HAMR_MANAGER_PATH="$<TARGET_FILE:hamr-manager>"
  HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
  HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>")
add_dependencies(server_app_experiment_test hamr-manager hamr-sim hamr-agent)

# Shards on real processes: two hamr-manager run-shard bundles imported by a
# real hamr-manager (small 3-v-3 synchronous games), and a shard of a plan
# naming an external team (hamr-test-team as a command) through --teams.
hamr_add_test(server_app_shard_test
  SOURCES shard_test.cpp
  DEPS hamr::test_support hamr::test_http nlohmann_json::nlohmann_json
  LABELS integration)
target_compile_definitions(server_app_shard_test PRIVATE
  HAMR_MANAGER_PATH="$<TARGET_FILE:hamr-manager>"
  HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
  HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>"
  HAMR_TEST_TEAM_PATH="$<TARGET_FILE:hamr-test-team>"
  HAMR_TEST_TEAM_START="${PROJECT_SOURCE_DIR}/tests/support/test_team_start.sh")
add_dependencies(server_app_shard_test hamr-manager hamr-sim hamr-agent hamr-test-team)
