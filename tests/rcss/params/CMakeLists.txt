hamr_add_test(rcss_params_test
  SOURCES server_params_test.cpp
  DEPS hamr::rcss_params)
