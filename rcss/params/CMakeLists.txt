hamr_add_library(rcss_params
  SOURCES
    hetero_generator.cpp
    param_value.cpp
    player_params.cpp
    player_type.cpp
    server_params.cpp
  DEPS hamr::rcss_core)
