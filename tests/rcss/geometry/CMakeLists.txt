hamr_add_test(rcss_geometry_test
  SOURCES
    angles_test.cpp
    field_test.cpp
    landmarks_test.cpp
  DEPS hamr::rcss_geometry)
