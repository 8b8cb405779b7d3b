# hamr::agent_telemetry — the robot's side of the manager link: telemetry
# events out (JSON lines on stdout, never blocking a cycle) and control
# messages in (JSON lines on stdin, validated).
find_package(nlohmann_json 3 REQUIRED)

hamr_add_library(agent_telemetry
  SOURCES
    control_message.cpp
    control_reader.cpp
    event_fields.cpp
    telemetry.cpp
    telemetry_sink.cpp
  DEPS hamr::agent_coordinator nlohmann_json::nlohmann_json Threads::Threads fmt::fmt)
