#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <netinet/in.h>

#include <tl/expected.hpp>

namespace hamr::agent::net {

// Why a socket operation failed.
enum class SocketError {
  // The host name did not resolve to an IPv4 address.
  Resolve,
  // socket(2), bind(2), sendto(2) or setsockopt(2) failed.
  System,
  // Nothing arrived within the timeout.
  Timeout,
  // A signal interrupted the wait (the caller checks its stop flag).
  Interrupted,
};

std::string_view to_string(SocketError error);

// A connectionless IPv4 UDP socket talking to one RCSS server. It sends to
// the server's well-known port until a datagram comes back, then to the port
// that datagram came from (rcssserver answers every client from a socket of
// its own). receive() waits in a blocking recvmmsg(2) (MSG_WAITFORONE, the
// wait set with SO_RCVTIMEO), so an idle robot uses no CPU, and that call
// also takes every datagram already queued: a server sends a cycle's
// sensations (sense_body, see, hears, think) at once, so a robot makes
// about one call per cycle instead of a poll and a recvfrom per datagram. Owns its descriptor (closed by the destructor); movable, not
// copyable; not thread-safe.
class UdpSocket {
 public:
  // Opens a socket bound to an ephemeral local port, aimed at host:port.
  [[nodiscard]] static tl::expected<UdpSocket, SocketError> open(const std::string& host,
                                                                  std::uint16_t port);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Sends `text` followed by a NUL byte (as rcssserver's own clients do) to
  // the current server endpoint.
  [[nodiscard]] tl::expected<void, SocketError> send(std::string_view text);
  // As send(), but always to the well-known port given to open().
  [[nodiscard]] tl::expected<void, SocketError> send_to_init_port(std::string_view text);

  // Waits up to `timeout` for one datagram and returns its text without
  // trailing NULs, in arrival order (datagrams taken by an earlier call
  // come first, without waiting). The sender becomes the server endpoint.
  // Timeout when nothing arrived; datagrams from other hosts are dropped.
  // The text is the socket's own buffer, valid until the next receive():
  // a robot parses each datagram once, so it is not copied (a see is a few
  // KiB, and one allocation and copy each were ~2% of a robot's CPU).
  [[nodiscard]] tl::expected<std::string_view, SocketError> receive(
      std::chrono::milliseconds timeout);

  // The port replies currently go to (the well-known port until a reply).
  [[nodiscard]] std::uint16_t server_port() const;
  [[nodiscard]] std::uint16_t local_port() const;
  // Points sends at the well-known port again (before a reconnect).
  void reset_server_endpoint() { server_ = init_; }

 private:
  UdpSocket(int fd, sockaddr_in init);

  // Datagrams one recvmmsg(2) takes at most.
  static constexpr std::size_t kBatch = 8;

  [[nodiscard]] tl::expected<void, SocketError> send_to(std::string_view text,
                                                        const sockaddr_in& to);
  // Takes the datagrams queued on the socket, waiting up to `wait` for the
  // first (not at all for 0); returns how many, or -1 with errno set
  // (EAGAIN: none came).
  int take_queued(std::chrono::milliseconds wait);
  // Sets SO_RCVTIMEO to `wait` (> 0) unless it is set so already.
  [[nodiscard]] bool set_receive_timeout(std::chrono::milliseconds wait);

  int fd_ = -1;
  sockaddr_in init_{};
  sockaddr_in server_{};
  // kBatch slots of one datagram each, contiguous; slot i holds
  // lengths_[i] bytes from sources_[i]. Slots next_ .. taken_-1 are not
  // returned yet.
  std::vector<char> slots_;
  std::array<std::size_t, kBatch> lengths_{};
  std::array<sockaddr_in, kBatch> sources_{};
  std::size_t next_ = 0;
  std::size_t taken_ = 0;
  // The SO_RCVTIMEO last set (0: never set, the socket blocks unbounded,
  // which no wait uses).
  std::chrono::milliseconds receive_timeout_{0};
};

}  // namespace hamr::agent::net
