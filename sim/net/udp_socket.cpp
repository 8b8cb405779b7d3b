#include "sim/net/udp_socket.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/ip/address.hpp>
#include <fmt/format.h>

namespace hamr::sim::net {

namespace asio = boost::asio;
using asio::ip::udp;

tl::expected<std::shared_ptr<UdpSocket>, std::string> UdpSocket::open(
    asio::io_context& io, const std::string& address, std::uint16_t port, SocketId id,
    std::deque<Datagram>& inbox) {
  boost::system::error_code error;
  const auto ip = asio::ip::make_address(address, error);
  if (error) {
    return tl::make_unexpected(fmt::format("bad bind address {}: {}", address, error.message()));
  }
  auto socket = std::make_shared<UdpSocket>(io, id, inbox);
  const udp::endpoint local(ip, port);
  socket->socket_.open(local.protocol(), error);
  if (!error) {
    socket->socket_.bind(local, error);
  }
  if (error) {
    return tl::make_unexpected(
        fmt::format("cannot bind UDP {}:{}: {}", address, port, error.message()));
  }
  socket->start();
  return socket;
}

UdpSocket::UdpSocket(asio::io_context& io, SocketId id, std::deque<Datagram>& inbox)
    : socket_(io), id_(id), inbox_(inbox) {}

std::uint16_t UdpSocket::local_port() const {
  boost::system::error_code error;
  const auto local = socket_.local_endpoint(error);
  return error ? 0 : local.port();
}

void UdpSocket::send(const Endpoint& to, std::string_view text) {
  send_buffer_.assign(text);
  send_buffer_.push_back('\0');
  send_raw(to, send_buffer_);
}

void UdpSocket::send_raw(const Endpoint& to, std::string_view bytes) {
  if (!socket_.is_open()) {
    return;
  }
  boost::system::error_code ignored;
  socket_.send_to(asio::buffer(bytes.data(), bytes.size()), to, 0, ignored);
}

void UdpSocket::close() {
  boost::system::error_code ignored;
  socket_.close(ignored);
}

void UdpSocket::do_receive() {
  // The handler holds a strong reference so a socket closed and dropped by
  // its owner stays valid until its last receive has completed.
  socket_.async_receive_from(
      asio::buffer(buffer_), from_,
      [self = shared_from_this()](const boost::system::error_code& error, std::size_t bytes) {
        self->on_receive(error, bytes);
      });
}

void UdpSocket::on_receive(const boost::system::error_code& error, std::size_t bytes) {
  if (error == asio::error::operation_aborted || !socket_.is_open()) {
    return;
  }
  // Other errors (ECONNREFUSED after sending to a vanished client, a
  // truncated datagram) concern one datagram, not the socket: keep going.
  if (!error || error == asio::error::message_size) {
    if (bytes > 0) {
      inbox_.push_back(Datagram{id_, from_, std::string(buffer_.data(), bytes)});
    }
  }
  do_receive();
}

}  // namespace hamr::sim::net
