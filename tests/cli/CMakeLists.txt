# hamrctl: unit tests of hamr::cli (no network: a scripted transport), and
# an end-to-end test against a real hamr-manager once that target exists.
find_package(nlohmann_json 3 REQUIRED)

hamr_add_test(cli_test
  SOURCES
    api_error_test.cpp
    app_test.cpp
    command_line_test.cpp
    exit_code_test.cpp
    experiment_commands_test.cpp
    net/http_transport_test.cpp
    net/url_test.cpp
    render/experiment_views_test.cpp
    render/history_views_test.cpp
    render/match_views_test.cpp
    render/robot_views_test.cpp
    render/table_test.cpp
    render/task_views_test.cpp
    render/team_views_test.cpp
    render/text_test.cpp
    watch/field_renderer_test.cpp
    watch/replay_control_test.cpp
    watch/watch_screen_test.cpp
  DEPS hamr::cli nlohmann_json::nlohmann_json)

if(TARGET hamr-manager)
  hamr_add_test(cli_hamrctl_test
    SOURCES hamrctl_test.cpp
    DEPS hamr::test_support nlohmann_json::nlohmann_json
    LABELS integration)
  target_compile_definitions(cli_hamrctl_test PRIVATE
    HAMR_MANAGER_PATH="$<TARGET_FILE:hamr-manager>"
    HAMRCTL_PATH="$<TARGET_FILE:hamrctl>"
    HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
    HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>")
  add_dependencies(cli_hamrctl_test hamr-manager hamrctl hamr-sim hamr-agent)
endif()
