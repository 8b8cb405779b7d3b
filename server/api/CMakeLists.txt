# hamr::server_api — the manager's REST/WebSocket API: request validation,
# the OpenAPI document (embedded at build time) and the route handlers.
find_package(nlohmann_json 3 REQUIRED)

# Embed openapi.json as a raw string; editing it re-runs the configure step.
set(openapi_file ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
file(READ ${openapi_file} HAMR_OPENAPI_TEXT)
if(HAMR_OPENAPI_TEXT MATCHES "\\)hamr_openapi\"")
  message(FATAL_ERROR "openapi.json contains the raw string delimiter )hamr_openapi\"")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${openapi_file})
set(openapi_source ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp)
configure_file(openapi_document.cpp.in ${openapi_source} @ONLY)

hamr_add_library(server_api
  SOURCES
    api.cpp
    api_error.cpp
    field_reader.cpp
    history_csv_source.cpp
    list_query.cpp
    match_request.cpp
    task_request.cpp
    team_catalog.cpp
    handlers/game_log_handlers.cpp
    handlers/experiment_handlers.cpp
    handlers/health_handlers.cpp
    handlers/history_handlers.cpp
    handlers/match_handlers.cpp
    handlers/request_context.cpp
    handlers/robot_handlers.cpp
    handlers/stream_handler.cpp
    handlers/task_handlers.cpp
    ${openapi_source}
  DEPS
    hamr::server_net
    hamr::server_store
    hamr::server_match
    hamr::agent_coordinator
    hamr::agent_sequencer
    hamr::agent_telemetry
    hamr::server_experiment_report
    nlohmann_json::nlohmann_json
    fmt::fmt
)
