#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

namespace hamr::test_support {

// A blocking UDP client of an RCSS server on 127.0.0.1, as the test clients
// and hamr-test-team use it: it sends to the well-known port until the
// server answers, then to the port the answer came from (rcssserver's
// one-socket-per-client rule). Owns its socket; not thread-safe.
class UdpClient {
 public:
  // Targets `server_port` on `host`.
  explicit UdpClient(std::uint16_t server_port, std::string host = "127.0.0.1");

  // Sends `text` plus a NUL byte to the current server endpoint.
  void send(std::string_view text);
  // Sends `bytes` exactly as given (for malformed-datagram tests).
  void send_raw(std::string_view bytes);
  // Sends to the well-known port, even after a dedicated port is known.
  void send_to_init_port(std::string_view text);

  // Waits up to `timeout` for one datagram. Its text is returned without
  // the trailing NUL; the sender's port becomes the server endpoint.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  // As receive(), but the bytes exactly as they arrived.
  std::optional<std::string> receive_raw(std::chrono::milliseconds timeout);

  // The server's dedicated port once a reply came (else the init port).
  std::uint16_t server_port() const { return server_.port(); }
  std::uint16_t local_port() const;
  // The socket's descriptor, for poll(2) over many clients.
  int native_handle() { return socket_.native_handle(); }

 private:
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint init_;
  boost::asio::ip::udp::endpoint server_;
};

}  // namespace hamr::test_support
