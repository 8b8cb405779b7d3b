# hamr::sim_log — monitor show frames and the RCG game log / RCL text log.
hamr_add_library(sim_log
  SOURCES
    game_log.cpp
    log_file.cpp
    log_name.cpp
    show.cpp
    text_log.cpp
  DEPS hamr::rcss_core hamr::rcss_params hamr::sim_sensors Eigen3::Eigen fmt::fmt)
