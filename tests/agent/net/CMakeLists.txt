hamr_add_test(agent_net_test
  SOURCES
    cycle_pacer_test.cpp
    datagram_socket_test.cpp
    server_connection_test.cpp
  DEPS hamr::agent_net Threads::Threads)
