#pragma once

#include <cstdint>
#include <string>

#include <boost/asio/generic/datagram_protocol.hpp>

namespace hamr::sim::net {

// Where a datagram comes from or goes to: an IPv4 UDP address, or an
// AF_UNIX datagram address of the local transport (local_welcome_name).
// Compared and ordered by its bytes, so it can key a map.
using Endpoint = boost::asio::generic::datagram_protocol::endpoint;

// Identifies one open socket of a Network (never reused within a Network).
using SocketId = int;

// One received datagram: the socket it arrived on, the sender and the
// payload exactly as received (at most kMaxDatagram bytes; longer ones are
// truncated, as rcssserver's 8192-byte buffer truncates them).
struct Datagram {
  SocketId socket = 0;
  Endpoint from;
  std::string text;
};

// rcssserver's receive buffer size (`MaxMesg`).
inline constexpr std::size_t kMaxDatagram = 8192;

// The local transport (docs/simulator.md, Local transport): beside a UDP
// welcome port P the simulator may bind an AF_UNIX datagram socket at the
// abstract name "hamr-rcss:P" (no trailing NUL in the address length). Our
// own clients on the same host reach it without the IP stack; the texts
// are the same as over UDP.
[[nodiscard]] Endpoint local_welcome_name(std::uint16_t port);

// An AF_UNIX address of length sizeof(sa_family_t): binding it makes the
// kernel choose a unique abstract name (autobind).
[[nodiscard]] Endpoint local_autobind_address();

// Whether `endpoint` is an AF_UNIX (local transport) address.
[[nodiscard]] bool is_local(const Endpoint& endpoint);

// The UDP port of an IPv4 endpoint; 0 for any other.
[[nodiscard]] std::uint16_t udp_port(const Endpoint& endpoint);

}  // namespace hamr::sim::net
