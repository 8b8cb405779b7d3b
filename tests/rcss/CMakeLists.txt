hamr_add_test(rcss_sexpr_test
  SOURCES sexpr/reader_test.cpp sexpr/value_test.cpp
  DEPS hamr::rcss)
hamr_add_test(rcss_params_test
  SOURCES params/server_params_test.cpp format/number_test.cpp
  DEPS hamr::rcss)
