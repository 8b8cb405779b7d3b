#include "tests/support/http/websocket_client.hpp"

#include <boost/asio/ip/address.hpp>
#include <boost/asio/socket_base.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/core/string.hpp>
#include <boost/beast/http/string_body.hpp>
#include <boost/beast/websocket/error.hpp>

namespace hamr::test_http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

namespace {

constexpr auto kConnectTimeout = std::chrono::seconds(10);

// Runs `ioc` until the started operation set `done` or `timeout` passed;
// on timeout cancels the socket and lets the operation finish aborted.
// Returns whether it completed by itself. Handlers of the stream's own
// timers may stay queued; they run during a later call.
bool run_bounded(asio::io_context& ioc, const bool& done, std::chrono::milliseconds timeout,
                 asio::ip::tcp::socket& socket) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  ioc.restart();
  while (!done) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline || ioc.run_one_for(deadline - now) == 0) {
      break;
    }
  }
  if (done) {
    return true;
  }
  beast::error_code ec;
  socket.cancel(ec);
  ioc.restart();
  while (!done && ioc.run_one() != 0) {
  }
  return false;
}

}  // namespace

WebSocketClient::WebSocketClient(std::string host, unsigned short port)
    : host_(std::move(host)), port_(port), ws_(ioc_) {}

tl::expected<void, UpgradeRefusal> WebSocketClient::connect(
    std::string_view target, const std::vector<std::pair<std::string, std::string>>& headers,
    int receive_buffer) {
  beast::error_code ec;
  const auto address = asio::ip::make_address(host_, ec);
  if (ec) {
    return tl::make_unexpected(UpgradeRefusal{0, "bad address: " + ec.message()});
  }
  auto& socket = beast::get_lowest_layer(ws_).socket();
  const asio::ip::tcp::endpoint endpoint(address, port_);
  socket.open(endpoint.protocol(), ec);
  if (!ec && receive_buffer > 0) {
    socket.set_option(asio::socket_base::receive_buffer_size(receive_buffer), ec);
  }
  if (ec) {
    return tl::make_unexpected(UpgradeRefusal{0, "socket: " + ec.message()});
  }
  bool done = false;
  beast::get_lowest_layer(ws_).expires_after(kConnectTimeout);
  beast::get_lowest_layer(ws_).async_connect(endpoint, [&](beast::error_code result) {
    ec = result;
    done = true;
  });
  run_bounded(ioc_, done, kConnectTimeout, socket);
  if (ec) {
    return tl::make_unexpected(UpgradeRefusal{0, "connect: " + ec.message()});
  }
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::client));
  ws_.set_option(websocket::stream_base::decorator([headers](websocket::request_type& request) {
    for (const auto& [name, value] : headers) {
      request.set(beast::string_view(name.data(), name.size()),
                  beast::string_view(value.data(), value.size()));
    }
  }));
  websocket::response_type response;
  done = false;
  const std::string host = host_ + ":" + std::to_string(port_);
  ws_.async_handshake(response, host, beast::string_view(target.data(), target.size()),
                      [&](beast::error_code result) {
                        ec = result;
                        done = true;
                      });
  if (!run_bounded(ioc_, done, kConnectTimeout, socket)) {
    return tl::make_unexpected(UpgradeRefusal{0, "handshake timeout"});
  }
  if (ec) {
    if (response.result_int() != 0 && response.result() != http::status::switching_protocols) {
      return tl::make_unexpected(
          UpgradeRefusal{static_cast<int>(response.result_int()), response.body()});
    }
    return tl::make_unexpected(UpgradeRefusal{0, "handshake: " + ec.message()});
  }
  open_ = true;
  return {};
}

tl::expected<std::string, std::string> WebSocketClient::read_text(
    std::chrono::milliseconds timeout) {
  if (!open_) {
    return tl::make_unexpected(std::string("not open"));
  }
  bool done = false;
  beast::error_code ec;
  ws_.async_read(buffer_, [&](beast::error_code result, std::size_t) {
    ec = result;
    done = true;
  });
  if (!run_bounded(ioc_, done, timeout, beast::get_lowest_layer(ws_).socket())) {
    open_ = false;
    return tl::make_unexpected(std::string("timeout"));
  }
  if (ec) {
    open_ = false;
    if (ec == websocket::error::closed) {
      close_reason_ = ws_.reason();
      return tl::make_unexpected("closed: " + std::string(ws_.reason().reason.c_str()));
    }
    return tl::make_unexpected(ec.message());
  }
  std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  return text;
}

tl::expected<void, std::string> WebSocketClient::write_text(std::string_view text) {
  if (!open_) {
    return tl::make_unexpected(std::string("not open"));
  }
  bool done = false;
  beast::error_code ec;
  ws_.text(true);
  ws_.async_write(asio::buffer(text.data(), text.size()),
                  [&](beast::error_code result, std::size_t) {
                    ec = result;
                    done = true;
                  });
  if (!run_bounded(ioc_, done, kConnectTimeout, beast::get_lowest_layer(ws_).socket())) {
    open_ = false;
    return tl::make_unexpected(std::string("timeout"));
  }
  if (ec) {
    open_ = false;
    return tl::make_unexpected(ec.message());
  }
  return {};
}

std::optional<websocket::close_reason> WebSocketClient::close_reason() const {
  return close_reason_;
}

void WebSocketClient::close() {
  if (!open_) {
    return;
  }
  open_ = false;
  bool done = false;
  ws_.async_close(websocket::close_code::normal, [&](beast::error_code) { done = true; });
  run_bounded(ioc_, done, kConnectTimeout, beast::get_lowest_layer(ws_).socket());
}

}  // namespace hamr::test_http
