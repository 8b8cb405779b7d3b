#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rcss/local_address.hpp"
#include "agent/net/datagram_socket.hpp"

namespace hamr::agent::net::testing {

// The server side of the protocol for tests, in-process: a welcome socket
// that takes the init datagram and a per-client socket that answers, as
// rcssserver and hamr-sim do. Over UDP both are on 127.0.0.1; locally the
// welcome socket is bound to the abstract name local_welcome_name(port())
// (port() derived from the process id, so parallel test processes do not
// meet, the next free one if taken) and the per-client socket is autobound.
// Blocking calls with timeouts; owns both sockets; used from one thread.
class FakeServer {
 public:
  explicit FakeServer(Transport transport = Transport::Udp) {
    if (transport == Transport::Udp) {
      init_ = open_udp();
      client_socket_ = open_udp();
      port_ = udp_port_of(init_);
    } else {
      open_local_welcome();
      client_socket_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
      sockaddr_un unnamed{};
      unnamed.sun_family = AF_UNIX;
      // Autobound, as hamr-sim's answering sockets are.
      (void)::bind(client_socket_, reinterpret_cast<const sockaddr*>(&unnamed),
                   offsetof(sockaddr_un, sun_path));
    }
  }
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;
  ~FakeServer() {
    ::close(init_);
    if (client_socket_ >= 0) {
      ::close(client_socket_);
    }
  }

  // The UDP welcome port, or the P of the local welcome name.
  [[nodiscard]] std::uint16_t port() const { return port_; }
  // UDP only: the per-client socket's port.
  [[nodiscard]] std::uint16_t client_port() const { return udp_port_of(client_socket_); }
  // Local only: the per-client socket's autobound name as
  // DatagramSocket::server_address() shows it ("@" and five hex digits).
  [[nodiscard]] std::string client_address() const {
    sockaddr_un address{};
    socklen_t size = sizeof(address);
    ::getsockname(client_socket_, reinterpret_cast<sockaddr*>(&address), &size);
    const auto name_size = size - offsetof(sockaddr_un, sun_path) - 1;
    std::string shown = "@";
    shown.append(address.sun_path + 1, name_size);
    return shown;
  }

  // The next datagram on the welcome socket (NULs stripped); its sender
  // becomes the client.
  std::optional<std::string> receive_init(std::chrono::milliseconds timeout) {
    return stripped(receive_datagram_on(init_, timeout));
  }
  // The next datagram on the per-client socket (NULs stripped).
  std::optional<std::string> receive(std::chrono::milliseconds timeout) {
    return stripped(receive_datagram_on(client_socket_, timeout));
  }
  // The next datagram on the per-client socket, byte for byte.
  std::optional<std::string> receive_datagram(std::chrono::milliseconds timeout) {
    return receive_datagram_on(client_socket_, timeout);
  }
  // Sends `text` + NUL to the client from the per-client socket.
  void send(std::string_view text) { send_from(client_socket_, text); }
  // Closes the per-client socket, as a server drops a player.
  void drop_client() {
    ::close(client_socket_);
    client_socket_ = -1;
  }
  // Local only: sends `text` + NUL to the client from a socket that was
  // never bound (no address to answer).
  void send_from_unnamed(std::string_view text) {
    const int unnamed = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    send_from(unnamed, text);
    ::close(unnamed);
  }

 private:
  static int open_udp() {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    (void)::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address));
    return fd;
  }

  static std::uint16_t udp_port_of(int fd) {
    sockaddr_in address{};
    socklen_t size = sizeof(address);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
    return ntohs(address.sin_port);
  }

  // Binds the welcome socket to hamr-rcss:P, P from 20000 + pid % 40000 on
  // to the first name nobody holds.
  void open_local_welcome() {
    init_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    const auto first = static_cast<unsigned>(::getpid()) % 40000U;
    for (unsigned tried = 0; tried < 40000U; ++tried) {
      port_ = static_cast<std::uint16_t>(20000U + (first + tried) % 40000U);
      const auto welcome = rcss::local_welcome_address(port_);
      if (::bind(init_, welcome.data(), welcome.length) == 0) {
        return;
      }
      if (errno != EADDRINUSE) {
        break;
      }
    }
    ::close(init_);
    throw std::runtime_error("FakeServer: no free hamr-rcss name");
  }

  void send_from(int fd, std::string_view text) {
    std::string datagram(text);
    datagram.push_back('\0');
    (void)::sendto(fd, datagram.data(), datagram.size(), 0,
                   reinterpret_cast<const sockaddr*>(&client_), client_size_);
  }

  std::optional<std::string> receive_datagram_on(int fd, std::chrono::milliseconds timeout) {
    pollfd entry{fd, POLLIN, 0};
    if (::poll(&entry, 1, static_cast<int>(timeout.count())) <= 0) {
      return std::nullopt;
    }
    char buffer[8192];
    client_size_ = sizeof(client_);
    const auto got = ::recvfrom(fd, buffer, sizeof(buffer), 0,
                                reinterpret_cast<sockaddr*>(&client_), &client_size_);
    if (got < 0) {
      return std::nullopt;
    }
    return std::string(buffer, static_cast<std::size_t>(got));
  }

  static std::optional<std::string> stripped(std::optional<std::string> text) {
    while (text && !text->empty() && text->back() == '\0') {
      text->pop_back();
    }
    return text;
  }

  int init_ = -1;
  int client_socket_ = -1;
  std::uint16_t port_ = 0;
  sockaddr_storage client_{};
  socklen_t client_size_ = 0;
};

// A v19 sense_body of a fresh player standing still at `time`.
inline std::string sense_body(int time) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) "
         "(dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
}

}  // namespace hamr::agent::net::testing
