#include "tests/support/udp_client.hpp"

#include <poll.h>

#include <array>

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/address.hpp>

namespace hamr::test_support {

namespace asio = boost::asio;
using asio::ip::udp;

UdpClient::UdpClient(std::uint16_t server_port, std::string host)
    : socket_(io_, udp::endpoint(udp::v4(), 0)),
      init_(asio::ip::make_address(host), server_port),
      server_(init_) {}

void UdpClient::send(std::string_view text) {
  std::string bytes(text);
  bytes.push_back('\0');
  send_raw(bytes);
}

void UdpClient::send_raw(std::string_view bytes) {
  boost::system::error_code ignored;
  socket_.send_to(asio::buffer(bytes.data(), bytes.size()), server_, 0, ignored);
}

void UdpClient::send_to_init_port(std::string_view text) {
  std::string bytes(text);
  bytes.push_back('\0');
  boost::system::error_code ignored;
  socket_.send_to(asio::buffer(bytes), init_, 0, ignored);
}

std::optional<std::string> UdpClient::receive(std::chrono::milliseconds timeout) {
  auto text = receive_raw(timeout);
  while (text && !text->empty() && text->back() == '\0') {
    text->pop_back();
  }
  return text;
}

std::optional<std::string> UdpClient::receive_raw(std::chrono::milliseconds timeout) {
  // poll(2) bounds the blocking receive; a client of a test must never hang.
  pollfd descriptor{socket_.native_handle(), POLLIN, 0};
  for (;;) {
    const int ready = ::poll(&descriptor, 1, static_cast<int>(timeout.count()));
    if (ready <= 0) {
      return std::nullopt;
    }
    std::array<char, 8192> buffer{};
    udp::endpoint from;
    boost::system::error_code error;
    const std::size_t bytes = socket_.receive_from(asio::buffer(buffer), from, 0, error);
    if (error) {
      // ECONNREFUSED from an earlier send: not a datagram, wait on.
      continue;
    }
    server_ = from;
    return std::string(buffer.data(), bytes);
  }
}

std::uint16_t UdpClient::local_port() const { return socket_.local_endpoint().port(); }

}  // namespace hamr::test_support
