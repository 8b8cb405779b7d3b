#pragma once

#include <string>

#include <boost/asio/ip/udp.hpp>

namespace hamr::sim::net {

using Endpoint = boost::asio::ip::udp::endpoint;

// Identifies one open socket of a Network (never reused within a Network).
using SocketId = int;

// One received UDP datagram: the socket it arrived on, the sender and the
// payload exactly as received (at most kMaxDatagram bytes; longer ones are
// truncated, as rcssserver's 8192-byte buffer truncates them).
struct Datagram {
  SocketId socket = 0;
  Endpoint from;
  std::string text;
};

// rcssserver's receive buffer size (`MaxMesg`).
inline constexpr std::size_t kMaxDatagram = 8192;

}  // namespace hamr::sim::net
