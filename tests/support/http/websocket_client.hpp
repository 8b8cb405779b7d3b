#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <boost/beast/websocket/stream.hpp>
#include <tl/expected.hpp>

namespace hamr::test_http {

// Why a WebSocket upgrade was refused: the HTTP status and body the server
// sent, or status 0 and a transport error's message.
struct UpgradeRefusal {
  int status = 0;
  std::string body;
};

// A synchronous WebSocket client for tests. Every call is bounded by its
// timeout so a broken server fails the test instead of hanging it.
// Thread-safety: none; one client per thread.
class WebSocketClient {
 public:
  WebSocketClient(std::string host, unsigned short port);

  // Opens the connection and performs the handshake for `target`
  // (e.g. "/api/v1/stream?match=1"), with extra request headers.
  // `receive_buffer` > 0 sets SO_RCVBUF first (a small one makes a client
  // that never reads back-pressure the server quickly).
  [[nodiscard]] tl::expected<void, UpgradeRefusal> connect(
      std::string_view target,
      const std::vector<std::pair<std::string, std::string>>& headers = {},
      int receive_buffer = 0);

  // The next text message, or the error (e.g. "closed: going away",
  // "timeout").
  [[nodiscard]] tl::expected<std::string, std::string> read_text(
      std::chrono::milliseconds timeout = std::chrono::seconds(10));

  // Sends one text message.
  [[nodiscard]] tl::expected<void, std::string> write_text(std::string_view text);

  // The close reason the server sent, once a read reported the close.
  [[nodiscard]] std::optional<boost::beast::websocket::close_reason> close_reason() const;

  // Starts the closing handshake and waits for the server's close (bounded).
  void close();

 private:
  std::string host_;
  unsigned short port_;
  boost::asio::io_context ioc_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::websocket::close_reason> close_reason_;
  bool open_ = false;
};

}  // namespace hamr::test_http
