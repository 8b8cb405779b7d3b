# hamr::rcss — the RCSS wire protocol shared by the simulator and the agent.
# Each subfolder adds its own sources with target_sources().
hamr_add_library(rcss
  SOURCES
    format/number.cpp
    params/server_params.cpp
    sexpr/reader.cpp
    sexpr/value.cpp
    sexpr/writer.cpp
  DEPS Eigen3::Eigen fmt::fmt)
