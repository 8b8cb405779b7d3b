#pragma once

#include <chrono>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <tl/expected.hpp>

namespace hamr::test_http {

// One HTTP response as a test sees it. Header names are lower-cased.
struct HttpResponse {
  int status = 0;
  std::map<std::string, std::string> headers;
  std::string body;

  // The header's value, or "" when absent (name in any case).
  [[nodiscard]] std::string header(std::string_view name) const;
};

// A synchronous HTTP/1.1 client for tests: one keep-alive connection to
// HOST:PORT, opened on the first request and reopened if the server closed
// it. Every call is bounded by the timeout (default 10 s) so a broken server
// fails the test instead of hanging it.
// Thread-safety: none; one client per thread.
class HttpClient {
 public:
  HttpClient(std::string host, unsigned short port,
             std::chrono::milliseconds timeout = std::chrono::seconds(10));

  // Sends one request and reads its response. `headers` are added as given
  // (e.g. {"Authorization", "Bearer x"}); a non-empty body gets
  // Content-Type application/json unless a header sets it. Returns the
  // transport error's message on failure.
  [[nodiscard]] tl::expected<HttpResponse, std::string> request(
      std::string_view method, std::string_view target, std::string_view body = {},
      const std::vector<std::pair<std::string, std::string>>& headers = {});

  // Writes raw bytes on the connection (opening it if needed): for
  // pipelining, malformed requests and oversized bodies.
  [[nodiscard]] tl::expected<void, std::string> send_raw(std::string_view bytes);

  // Reads one response from the connection (after send_raw). `head_request`
  // marks the answer to a HEAD (no body follows).
  [[nodiscard]] tl::expected<HttpResponse, std::string> read_response(bool head_request = false);

  // Waits until the server closes the connection; true when it did within
  // the timeout (bytes that arrive first are discarded).
  [[nodiscard]] bool wait_closed();

  // Whether a connection is open (the server may since have closed it).
  [[nodiscard]] bool connected() const;

  void close();

 private:
  [[nodiscard]] tl::expected<void, std::string> ensure_connected();

  std::string host_;
  unsigned short port_;
  std::chrono::milliseconds timeout_;
  boost::asio::io_context ioc_;
  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  bool connected_ = false;
};

}  // namespace hamr::test_http
