#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/socket.h>

#include <tl/expected.hpp>

namespace hamr::agent::net {

// Why a socket operation failed.
enum class SocketError {
  // The host name did not resolve to an IPv4 address.
  Resolve,
  // socket(2), bind(2), sendto(2) or setsockopt(2) failed.
  System,
  // sendto(2): nobody is bound to the address (ECONNREFUSED; a local
  // server that is not up yet or gone: UDP never says so).
  Refused,
  // Nothing arrived within the timeout.
  Timeout,
  // A signal interrupted the wait (the caller checks its stop flag).
  Interrupted,
};

std::string_view to_string(SocketError error);

// How a client reaches the server. Udp: IPv4 UDP to host:port, what
// rcssserver and every RCSS program speak. Local: AF_UNIX datagram sockets
// in Linux's abstract namespace, which only hamr-sim offers beside its UDP
// ports (the kernel's loopback UDP path is about 30 % of a synchronous
// game's CPU); the texts are the same. docs/agent.md.
enum class Transport { Udp, Local };

// "udp" or "local".
std::string_view to_string(Transport transport);
// The transport named `name` ("udp", "local"); anything else is refused
// with a sentence naming the choices.
[[nodiscard]] tl::expected<Transport, std::string> parse_transport(std::string_view name);

// The welcome address as a log shows it: "HOST:PORT" over UDP,
// "@hamr-rcss:PORT" locally.
[[nodiscard]] std::string welcome_address(Transport transport, const std::string& host,
                                          std::uint16_t port);

// A connectionless datagram socket talking to one RCSS server, over UDP or
// the local transport. It sends to the server's welcome address (UDP
// host:port, or the abstract name local_welcome_name(port)) until a
// datagram comes back, then to the address that datagram came from
// (rcssserver and hamr-sim answer every client from a socket of their
// own). A local socket is autobound (the kernel gives it a unique abstract
// name) so that the server can answer it. receive() waits in a blocking
// recvmmsg(2) (MSG_WAITFORONE, the wait set with SO_RCVTIMEO), so an idle
// robot uses no CPU, and that call also takes every datagram already
// queued: a server sends a cycle's sensations (sense_body, see, hears,
// think) at once, so a robot makes about one call per cycle instead of a
// poll and a recvfrom per datagram. Owns its descriptor (closed by the
// destructor); movable, not copyable; not thread-safe.
class DatagramSocket {
 public:
  // Opens a socket of `transport` aimed at the welcome address of `port`:
  // Udp binds an ephemeral local port and resolves `host` (IPv4); Local
  // ignores `host`.
  [[nodiscard]] static tl::expected<DatagramSocket, SocketError> open(Transport transport,
                                                                      const std::string& host,
                                                                      std::uint16_t port);

  DatagramSocket(DatagramSocket&& other) noexcept;
  DatagramSocket& operator=(DatagramSocket&& other) noexcept;
  DatagramSocket(const DatagramSocket&) = delete;
  DatagramSocket& operator=(const DatagramSocket&) = delete;
  ~DatagramSocket();

  // Sends `text` followed by a NUL byte (as rcssserver's own clients do) to
  // the current server endpoint.
  [[nodiscard]] tl::expected<void, SocketError> send(std::string_view text);
  // As send(), but always to the welcome address given to open().
  [[nodiscard]] tl::expected<void, SocketError> send_to_init_port(std::string_view text);

  // Waits up to `timeout` for one datagram and returns its text without
  // trailing NULs, in arrival order (datagrams taken by an earlier call
  // come first, without waiting). The sender becomes the server endpoint.
  // Timeout when nothing arrived. Datagrams that cannot be from the server
  // are dropped: over UDP those from other hosts, locally those from an
  // unnamed (never bound) socket, which could not be answered.
  // The text is the socket's own buffer, valid until the next receive():
  // a robot parses each datagram once, so it is not copied (a see is a few
  // KiB, and one allocation and copy each were ~2% of a robot's CPU).
  [[nodiscard]] tl::expected<std::string_view, SocketError> receive(
      std::chrono::milliseconds timeout);

  [[nodiscard]] Transport transport() const { return transport_; }
  // UDP: the port sends currently go to (the welcome port until a reply).
  // Local: the port of the welcome name, always (a server's answering
  // socket has an autobound name, no port; server_address() shows it).
  [[nodiscard]] std::uint16_t server_port() const;
  // UDP: our ephemeral port. Local: 0 (our address is an autobound name).
  [[nodiscard]] std::uint16_t local_port() const;
  // Where sends currently go, for logs: "127.0.0.1:40123" over UDP;
  // locally "@" and the abstract name ("@hamr-rcss:6000", then e.g.
  // "@0003f"), bytes outside printable ASCII as \xNN.
  [[nodiscard]] std::string server_address() const;
  // Points sends at the welcome address again (before a reconnect).
  void reset_server_endpoint() { server_ = init_; }

 private:
  // A socket address of either family and its length.
  struct Address {
    sockaddr_storage storage{};
    socklen_t length = 0;
  };

  DatagramSocket(int fd, Transport transport, Address init, std::uint16_t welcome_port);

  // Datagrams one recvmmsg(2) takes at most.
  static constexpr std::size_t kBatch = 8;

  [[nodiscard]] tl::expected<void, SocketError> send_to(std::string_view text, const Address& to);
  // Whether a datagram from `source` may be the server's (see receive()).
  [[nodiscard]] bool from_server(const Address& source) const;
  // Takes the datagrams queued on the socket, waiting up to `wait` for the
  // first (not at all for 0); returns how many, or -1 with errno set
  // (EAGAIN: none came).
  int take_queued(std::chrono::milliseconds wait);
  // Sets SO_RCVTIMEO to `wait` (> 0) unless it is set so already.
  [[nodiscard]] bool set_receive_timeout(std::chrono::milliseconds wait);

  int fd_ = -1;
  Transport transport_ = Transport::Udp;
  std::uint16_t welcome_port_ = 0;
  Address init_;
  Address server_;
  // kBatch slots of one datagram each, contiguous; slot i holds
  // lengths_[i] bytes from sources_[i]. Slots next_ .. taken_-1 are not
  // returned yet.
  std::vector<char> slots_;
  std::array<std::size_t, kBatch> lengths_{};
  std::array<Address, kBatch> sources_{};
  std::size_t next_ = 0;
  std::size_t taken_ = 0;
  // The SO_RCVTIMEO last set (0: never set, the socket blocks unbounded,
  // which no wait uses).
  std::chrono::milliseconds receive_timeout_{0};
};

}  // namespace hamr::agent::net
