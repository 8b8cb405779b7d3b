#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <tl/expected.hpp>

#include "sim/net/datagram.hpp"
#include "sim/net/datagram_io.hpp"

namespace hamr::sim::net {

// One bound, non-blocking UDP socket. It keeps a readiness wait pending at
// all times; each time the socket becomes readable it drains every waiting
// datagram into an inbox owned by its Network, and it sends what was
// queued for it in batches on flush(). Lives in a shared_ptr so a pending
// wait keeps it alive after close(). Runs on the Network's io_context
// thread only; not thread-safe.
class UdpSocket : public std::enable_shared_from_this<UdpSocket> {
 public:
  // Binds `address`:`port` (port 0: an ephemeral port). Error: the reason
  // text (address unparsable, port in use, …). `io` and `inbox` must
  // outlive the socket.
  [[nodiscard]] static tl::expected<std::shared_ptr<UdpSocket>, std::string> open(
      boost::asio::io_context& io, DatagramIo& datagram_io, const std::string& address,
      std::uint16_t port, SocketId id, std::deque<Datagram>& inbox);

  UdpSocket(boost::asio::io_context& io, DatagramIo& datagram_io, SocketId id,
            std::deque<Datagram>& inbox);
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Starts the endless wait-and-drain loop.
  void start() { do_wait(); }

  // The bound local port.
  [[nodiscard]] std::uint16_t local_port() const;

  // Connects the socket to `peer` (as rcssserver connects a client's
  // socket): from then on the kernel delivers only `peer`'s datagrams to it,
  // and datagrams queued for `peer` leave without an address, on the route
  // the connection cached, which spares a route lookup per datagram. If the
  // kernel refuses, the socket stays unconnected and works as before.
  void connect(const Endpoint& peer);

  // Queues `text` followed by one NUL byte (rcssserver sends strlen+1
  // bytes) until flush().
  void send(const Endpoint& to, std::string_view text);

  // Queues `bytes` exactly as given until flush().
  void send_raw(const Endpoint& to, std::string_view bytes);

  // Whether datagrams are queued.
  [[nodiscard]] bool has_queued() const { return !outbox_.empty(); }

  // Sends every queued datagram, in order. Send errors (e.g. a datagram too
  // long for UDP) drop that datagram: UDP promises nothing and the match
  // must go on.
  void flush();

  // Sends what is queued, then closes the socket; the pending wait ends
  // with operation_aborted.
  void close();

 private:
  void do_wait();
  void on_readable(const boost::system::error_code& error);

  boost::asio::ip::udp::socket socket_;
  DatagramIo& datagram_io_;
  SocketId id_;
  std::deque<Datagram>& inbox_;
  Outbox outbox_;
  // Set once connect() succeeded.
  std::optional<Endpoint> peer_;
};

}  // namespace hamr::sim::net
