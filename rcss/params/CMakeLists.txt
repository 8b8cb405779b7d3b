hamr_add_library(rcss_params
  SOURCES
    player_type.cpp
    server_params.cpp
  DEPS hamr::rcss_core)
