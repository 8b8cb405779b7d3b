#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <tl/expected.hpp>

#include "sim/net/datagram.hpp"

namespace hamr::sim::net {

// One bound UDP socket that keeps a receive pending at all times and
// appends what arrives to an inbox owned by its Network. Lives in a
// shared_ptr so a pending receive keeps it alive after close(). Runs on the
// Network's io_context thread only; not thread-safe.
class UdpSocket : public std::enable_shared_from_this<UdpSocket> {
 public:
  // Binds `address`:`port` (port 0: an ephemeral port). Error: the reason
  // text (address unparsable, port in use, …).
  [[nodiscard]] static tl::expected<std::shared_ptr<UdpSocket>, std::string> open(
      boost::asio::io_context& io, const std::string& address, std::uint16_t port, SocketId id,
      std::deque<Datagram>& inbox);

  UdpSocket(boost::asio::io_context& io, SocketId id, std::deque<Datagram>& inbox);
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Starts the endless receive loop.
  void start() { do_receive(); }

  // The bound local port.
  [[nodiscard]] std::uint16_t local_port() const;

  // Sends `text` followed by one NUL byte (rcssserver sends strlen+1
  // bytes). Send errors (e.g. the peer is gone) are dropped: UDP promises
  // nothing and the match must go on.
  void send(const Endpoint& to, std::string_view text);

  // Sends `bytes` exactly as given.
  void send_raw(const Endpoint& to, std::string_view bytes);

  // Closes the socket; the pending receive ends with operation_aborted.
  void close();

 private:
  void do_receive();
  void on_receive(const boost::system::error_code& error, std::size_t bytes);

  boost::asio::ip::udp::socket socket_;
  SocketId id_;
  std::deque<Datagram>& inbox_;
  std::array<char, kMaxDatagram> buffer_{};
  Endpoint from_;
  std::string send_buffer_;
};

}  // namespace hamr::sim::net
