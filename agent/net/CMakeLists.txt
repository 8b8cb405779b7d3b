# hamr::agent_net — the robot's datagram connection to an RCSS server (UDP,
# or hamr-sim's local transport): init or reconnect handshake, the parameter
# messages, datagrams in and commands out, and the synchronous/real-time
# cycle pacing.
hamr_add_library(agent_net
  SOURCES
    cycle_pacer.cpp
    datagram_socket.cpp
    server_connection.cpp
    server_info.cpp
  DEPS hamr::rcss_sensors hamr::rcss_params hamr::rcss_core fmt::fmt)
