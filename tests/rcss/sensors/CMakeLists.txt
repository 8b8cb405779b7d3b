hamr_add_test(rcss_sensors_test
  SOURCES
    fullstate_test.cpp
    hear_test.cpp
    see_test.cpp
    sense_body_test.cpp
    server_message_test.cpp
  DEPS hamr::rcss_sensors)
