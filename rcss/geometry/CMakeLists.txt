# hamr::rcss_geometry — RCSS pitch constants, landmarks and angle helpers.
hamr_add_library(rcss_geometry
  SOURCES
    angles.cpp
    field.cpp
    landmarks.cpp
  DEPS hamr::rcss_core Eigen3::Eigen)
