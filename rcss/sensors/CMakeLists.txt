# hamr::rcss_sensors — typed server→client messages (see, sense_body, hear,
# fullstate, replies) for agents and test clients.
hamr_add_library(rcss_sensors
  SOURCES
    fields.cpp
    fullstate.cpp
    hear.cpp
    see.cpp
    sense_body.cpp
    server_message.cpp
  DEPS hamr::rcss_commands hamr::rcss_core fmt::fmt)
