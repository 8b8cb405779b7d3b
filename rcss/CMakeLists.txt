# hamr::rcss — the RCSS wire protocol shared by the simulator and the agent.
# hamr::rcss_core holds the S-expression reader/writer, number formatting and
# play modes; each subfolder is a library of its own; hamr::rcss links them all.
hamr_add_library(rcss_core
  SOURCES
    format/number.cpp
    local_address.cpp
    play_mode.cpp
    sexpr/document.cpp
    sexpr/reader.cpp
    sexpr/value.cpp
    sexpr/writer.cpp
  DEPS Eigen3::Eigen fmt::fmt)

add_subdirectory(params)
add_subdirectory(geometry)
add_subdirectory(commands)
add_subdirectory(sensors)

add_library(hamr_rcss INTERFACE)
add_library(hamr::rcss ALIAS hamr_rcss)
target_link_libraries(hamr_rcss INTERFACE hamr::rcss_core
  $<TARGET_NAME_IF_EXISTS:hamr_rcss_params>
  $<TARGET_NAME_IF_EXISTS:hamr_rcss_geometry>
  $<TARGET_NAME_IF_EXISTS:hamr_rcss_commands>
  $<TARGET_NAME_IF_EXISTS:hamr_rcss_sensors>)
