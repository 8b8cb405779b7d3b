#include "sim/net/udp_socket.hpp"

#include <boost/asio/error.hpp>
#include <boost/asio/ip/address.hpp>
#include <fmt/format.h>

namespace hamr::sim::net {

namespace asio = boost::asio;
using asio::ip::udp;

tl::expected<std::shared_ptr<UdpSocket>, std::string> UdpSocket::open(
    asio::io_context& io, DatagramIo& datagram_io, const std::string& address,
    std::uint16_t port, SocketId id, std::deque<Datagram>& inbox) {
  boost::system::error_code error;
  const auto ip = asio::ip::make_address(address, error);
  if (error) {
    return tl::make_unexpected(fmt::format("bad bind address {}: {}", address, error.message()));
  }
  auto socket = std::make_shared<UdpSocket>(io, datagram_io, id, inbox);
  const udp::endpoint local(ip, port);
  socket->socket_.open(local.protocol(), error);
  if (!error) {
    socket->socket_.bind(local, error);
  }
  if (!error) {
    // recvmmsg must return at EAGAIN instead of sleeping, and sendmmsg must
    // never sleep inside a batch (DatagramIo waits for room itself).
    socket->socket_.non_blocking(true, error);
  }
  if (error) {
    return tl::make_unexpected(
        fmt::format("cannot bind UDP {}:{}: {}", address, port, error.message()));
  }
  socket->start();
  return socket;
}

UdpSocket::UdpSocket(asio::io_context& io, DatagramIo& datagram_io, SocketId id,
                     std::deque<Datagram>& inbox)
    : socket_(io), datagram_io_(datagram_io), id_(id), inbox_(inbox) {}

std::uint16_t UdpSocket::local_port() const {
  boost::system::error_code error;
  const auto local = socket_.local_endpoint(error);
  return error ? 0 : local.port();
}

void UdpSocket::connect(const Endpoint& peer) {
  boost::system::error_code error;
  socket_.connect(peer, error);
  if (!error) {
    peer_ = peer;
  }
}

void UdpSocket::send(const Endpoint& to, std::string_view text) {
  outbox_.push(to, text, true);
}

void UdpSocket::send_raw(const Endpoint& to, std::string_view bytes) {
  outbox_.push(to, bytes, false);
}

void UdpSocket::flush() {
  if (!socket_.is_open()) {
    outbox_.clear();
    return;
  }
  if (!outbox_.empty()) {
    datagram_io_.send(socket_.native_handle(), outbox_, peer_ ? &*peer_ : nullptr);
  }
}

void UdpSocket::close() {
  flush();
  boost::system::error_code ignored;
  socket_.close(ignored);
}

void UdpSocket::do_wait() {
  // The handler holds a strong reference so a socket closed and dropped by
  // its owner stays valid until its last wait has completed. Arming a wait
  // re-registers the descriptor with Asio's epoll reactor (one epoll_ctl),
  // which reports a socket that is already readable at once, so no datagram
  // that arrived after the drain is left waiting for another one.
  socket_.async_wait(udp::socket::wait_read,
                     [self = shared_from_this()](const boost::system::error_code& error) {
                       self->on_readable(error);
                     });
}

void UdpSocket::on_readable(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted || !socket_.is_open()) {
    return;
  }
  datagram_io_.receive(socket_.native_handle(), id_, inbox_);
  do_wait();
}

}  // namespace hamr::sim::net
