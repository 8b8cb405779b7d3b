hamr_add_test(rcss_core_test
  SOURCES sexpr/document_test.cpp sexpr/reader_test.cpp sexpr/value_test.cpp format/number_test.cpp play_mode_test.cpp
  DEPS hamr::rcss_core)
add_subdirectory(params)
add_subdirectory(geometry)
add_subdirectory(commands)
add_subdirectory(sensors)
