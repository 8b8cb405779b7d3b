#include "sim/net/datagram_socket.hpp"

#include <boost/asio/error.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/udp.hpp>
#include <fmt/format.h>

namespace hamr::sim::net {

namespace asio = boost::asio;

tl::expected<std::shared_ptr<DatagramSocket>, std::string> DatagramSocket::open_udp(
    asio::io_context& io, DatagramIo& datagram_io, const std::string& address,
    std::uint16_t port, SocketId id, std::deque<Datagram>& inbox) {
  boost::system::error_code error;
  const auto ip = asio::ip::make_address(address, error);
  if (error) {
    return tl::make_unexpected(fmt::format("bad bind address {}: {}", address, error.message()));
  }
  auto socket = std::make_shared<DatagramSocket>(io, datagram_io, id, inbox);
  if (auto bound = bind_and_start(*socket, Endpoint(asio::ip::udp::endpoint(ip, port))); !bound) {
    return tl::make_unexpected(
        fmt::format("cannot bind UDP {}:{}: {}", address, port, bound.error().message()));
  }
  return socket;
}

tl::expected<std::shared_ptr<DatagramSocket>, std::string> DatagramSocket::open_local(
    asio::io_context& io, DatagramIo& datagram_io, const Endpoint& name, SocketId id,
    std::deque<Datagram>& inbox) {
  auto socket = std::make_shared<DatagramSocket>(io, datagram_io, id, inbox);
  socket->local_ = true;
  if (auto bound = bind_and_start(*socket, name); !bound) {
    return tl::make_unexpected(bound.error().message());
  }
  return socket;
}

tl::expected<void, boost::system::error_code> DatagramSocket::bind_and_start(
    DatagramSocket& socket, const Endpoint& local) {
  boost::system::error_code error;
  socket.socket_.open(local.protocol(), error);
  if (!error) {
    socket.socket_.bind(local, error);
  }
  if (!error) {
    // recvmmsg must return at EAGAIN instead of sleeping, and sendmmsg must
    // never sleep inside a batch (DatagramIo waits for room itself).
    socket.socket_.non_blocking(true, error);
  }
  if (error) {
    return tl::make_unexpected(error);
  }
  socket.do_wait();
  return {};
}

DatagramSocket::DatagramSocket(asio::io_context& io, DatagramIo& datagram_io, SocketId id,
                               std::deque<Datagram>& inbox)
    : socket_(io), datagram_io_(datagram_io), id_(id), inbox_(inbox) {}

std::uint16_t DatagramSocket::local_port() const {
  boost::system::error_code error;
  const auto local = socket_.local_endpoint(error);
  return error ? 0 : udp_port(local);
}

void DatagramSocket::connect(const Endpoint& peer) {
  boost::system::error_code error;
  socket_.connect(peer, error);
  if (!error) {
    peer_ = peer;
  }
}

void DatagramSocket::send(const Endpoint& to, std::string_view text) {
  outbox_.push(to, text, true);
}

void DatagramSocket::send_raw(const Endpoint& to, std::string_view bytes) {
  outbox_.push(to, bytes, false);
}

void DatagramSocket::flush() {
  if (!socket_.is_open()) {
    outbox_.clear();
    return;
  }
  if (outbox_.empty()) {
    return;
  }
  if (datagram_io_.send(socket_.native_handle(), outbox_, peer_ ? &*peer_ : nullptr, local_)) {
    return;
  }
  if (outbox_.size() > kMaxBacklog) {
    outbox_.clear();
    return;
  }
  wait_writable();
}

void DatagramSocket::wait_writable() {
  if (waiting_writable_) {
    return;
  }
  waiting_writable_ = true;
  socket_.async_wait(asio::socket_base::wait_write,
                     [self = shared_from_this()](const boost::system::error_code& error) {
                       self->waiting_writable_ = false;
                       if (error != asio::error::operation_aborted) {
                         self->flush();
                       }
                     });
}

void DatagramSocket::close() {
  flush();
  boost::system::error_code ignored;
  socket_.close(ignored);
}

void DatagramSocket::do_wait() {
  // The handler holds a strong reference so a socket closed and dropped by
  // its owner stays valid until its last wait has completed. Arming a wait
  // re-registers the descriptor with Asio's epoll reactor (one epoll_ctl),
  // which reports a socket that is already readable at once, so no datagram
  // that arrived after the drain is left waiting for another one.
  socket_.async_wait(asio::socket_base::wait_read,
                     [self = shared_from_this()](const boost::system::error_code& error) {
                       self->on_readable(error);
                     });
}

void DatagramSocket::on_readable(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted || !socket_.is_open()) {
    return;
  }
  datagram_io_.receive(socket_.native_handle(), id_, inbox_);
  do_wait();
}

}  // namespace hamr::sim::net
