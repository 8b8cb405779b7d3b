# hamr::server_app — the manager's wiring (store + match runners + hub +
# API), its command line and token; hamr-manager is its thin main.
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

hamr_add_library(server_app
  SOURCES
    app.cpp
    app_options.cpp
    manager.cpp
    match_recorder.cpp
    run_shard.cpp
    token.cpp
  DEPS
    hamr::server_api
    hamr::server_experiment
    hamr::server_match
    hamr::server_net
    hamr::server_store
    hamr::server_supervisor
    CLI11::CLI11
    spdlog::spdlog
    fmt::fmt
    Threads::Threads
)
# Defaults for a manager run from the build tree; an installed one finds its
# programs next to itself.
target_compile_definitions(hamr_server_app PRIVATE
  HAMR_DEFAULT_SIM="${PROJECT_BINARY_DIR}/sim/match/hamr-sim"
  HAMR_DEFAULT_AGENT="${PROJECT_BINARY_DIR}/agent/hamr-agent"
  HAMR_DEFAULT_LOOPBACK_BIND="$<TARGET_FILE:hamr-loopback-bind>"
  HAMR_DEFAULT_WEB_ROOT="${PROJECT_SOURCE_DIR}/web")

hamr_add_executable(hamr-manager SOURCES main.cpp DEPS hamr::server_app)
add_dependencies(hamr-manager hamr-loopback-bind)
