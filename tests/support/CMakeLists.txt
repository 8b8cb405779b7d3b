# hamr::test_support — test doubles and a small scripted RCSS client library;
# hamr-test-team connects a scripted team to a server.
hamr_add_library(test_support
  SOURCES
    child_process.cpp
    free_ports.cpp
    local_client.cpp
    scripted_player.cpp
    test_team.cpp
    udp_client.cpp
    wait.cpp
  DEPS hamr::rcss_sensors hamr::rcss_params hamr::rcss_core Boost::boost Threads::Threads
       fmt::fmt)

# A whole match of hamr-agent robots on hamr-sim against hamr-test-team, for
# the integration tests and the auction agreement benchmark.
find_package(nlohmann_json 3 REQUIRED)
hamr_add_library(test_agent_match
  SOURCES agent_match.cpp
  DEPS hamr::test_support nlohmann_json::nlohmann_json)

hamr_add_executable(hamr-test-team
  SOURCES test_team_main.cpp
  DEPS hamr::test_support)
add_subdirectory(http)
