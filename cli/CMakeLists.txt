# hamrctl — the terminal client of hamr-manager: hamr::cli (arguments,
# HTTP/WebSocket transport, views, live watch) and a thin main.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

hamr_add_library(cli
  SOURCES
    api_error.cpp
    app.cpp
    command_line.cpp
    exit_code.cpp
    experiment_commands.cpp
    experiment_follow.cpp
    net/http_transport.cpp
    net/url.cpp
    render/experiment_views.cpp
    render/history_views.cpp
    render/match_views.cpp
    render/robot_views.cpp
    render/table.cpp
    render/task_views.cpp
    render/team_views.cpp
    render/text.cpp
    render/thesis_chapter5.cpp
    watch/field_renderer.cpp
    watch/replay_control.cpp
    watch/replay_history.cpp
    watch/replay_source.cpp
    watch/terminal_keys.cpp
    watch/watch_screen.cpp
  DEPS hamr::rcss_geometry CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Boost::boost
       Threads::Threads)

hamr_add_executable(hamrctl
  SOURCES main.cpp
  DEPS hamr::cli)
