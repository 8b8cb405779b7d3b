# hamr::agent_net — the robot's UDP connection to an RCSS server: init or
# reconnect handshake, the parameter messages, datagrams in and commands out,
# and the synchronous/real-time cycle pacing.
hamr_add_library(agent_net
  SOURCES
    cycle_pacer.cpp
    server_connection.cpp
    server_info.cpp
    udp_socket.cpp
  DEPS hamr::rcss_sensors hamr::rcss_params hamr::rcss_core fmt::fmt)
