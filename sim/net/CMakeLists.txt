# hamr::sim_net — the simulator's sockets (Boost.Asio; UDP, and AF_UNIX for the local transport), one per client,
# with batched receives and sends (recvmmsg/sendmmsg).
hamr_add_library(sim_net
  SOURCES
    compression.cpp
    datagram.cpp
    datagram_io.cpp
    datagram_socket.cpp
    network.cpp
  DEPS hamr::sim_clock hamr::rcss_core Boost::boost Threads::Threads ZLIB::ZLIB fmt::fmt)
