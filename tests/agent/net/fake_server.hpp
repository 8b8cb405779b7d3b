#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hamr::agent::net::testing {

// The server side of the protocol for tests, in-process on 127.0.0.1: a
// well-known socket that takes the init datagram and a per-client socket that
// answers, as rcssserver does. Blocking calls with timeouts; owns both
// sockets; used from one thread.
class FakeServer {
 public:
  FakeServer() : init_(open_socket()), client_socket_(open_socket()) {}
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;
  ~FakeServer() {
    ::close(init_);
    ::close(client_socket_);
  }

  [[nodiscard]] std::uint16_t port() const { return port_of(init_); }
  [[nodiscard]] std::uint16_t client_port() const { return port_of(client_socket_); }

  // The next datagram on the well-known port (NULs stripped); its sender
  // becomes the client.
  std::optional<std::string> receive_init(std::chrono::milliseconds timeout) {
    return receive_on(init_, timeout);
  }
  // The next datagram on the per-client port.
  std::optional<std::string> receive(std::chrono::milliseconds timeout) {
    return receive_on(client_socket_, timeout);
  }
  // Sends `text` + NUL to the client from the per-client port.
  void send(std::string_view text) {
    std::string datagram(text);
    datagram.push_back('\0');
    (void)::sendto(client_socket_, datagram.data(), datagram.size(), 0,
                   reinterpret_cast<const sockaddr*>(&client_), sizeof(client_));
  }

 private:
  static int open_socket() {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    (void)::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address));
    return fd;
  }

  static std::uint16_t port_of(int fd) {
    sockaddr_in address{};
    socklen_t size = sizeof(address);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
    return ntohs(address.sin_port);
  }

  std::optional<std::string> receive_on(int fd, std::chrono::milliseconds timeout) {
    pollfd entry{fd, POLLIN, 0};
    if (::poll(&entry, 1, static_cast<int>(timeout.count())) <= 0) {
      return std::nullopt;
    }
    char buffer[8192];
    socklen_t size = sizeof(client_);
    const auto got = ::recvfrom(fd, buffer, sizeof(buffer), 0,
                                reinterpret_cast<sockaddr*>(&client_), &size);
    if (got < 0) {
      return std::nullopt;
    }
    std::string text(buffer, static_cast<std::size_t>(got));
    while (!text.empty() && text.back() == '\0') {
      text.pop_back();
    }
    return text;
  }

  int init_;
  int client_socket_;
  sockaddr_in client_{};
};

// A v19 sense_body of a fresh player standing still at `time`.
inline std::string sense_body(int time) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) "
         "(dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
}

}  // namespace hamr::agent::net::testing
