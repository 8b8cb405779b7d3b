#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/generic/datagram_protocol.hpp>
#include <boost/asio/io_context.hpp>
#include <tl/expected.hpp>

#include "sim/net/datagram.hpp"
#include "sim/net/datagram_io.hpp"

namespace hamr::sim::net {

// One bound, non-blocking datagram socket: IPv4 UDP, or AF_UNIX for the
// local transport (local_welcome_name). It keeps a readiness wait pending
// at all times; each time the socket becomes readable it drains every
// waiting datagram into an inbox owned by its Network, and it sends what
// was queued for it in batches on flush(). Lives in a shared_ptr so a
// pending wait keeps it alive after close(). Runs on the Network's
// io_context thread only; not thread-safe.
class DatagramSocket : public std::enable_shared_from_this<DatagramSocket> {
 public:
  // Binds UDP `address`:`port` (port 0: an ephemeral port). Error: the
  // reason text (address unparsable, port in use, …). `io`, `datagram_io`
  // and `inbox` must outlive the socket.
  [[nodiscard]] static tl::expected<std::shared_ptr<DatagramSocket>, std::string> open_udp(
      boost::asio::io_context& io, DatagramIo& datagram_io, const std::string& address,
      std::uint16_t port, SocketId id, std::deque<Datagram>& inbox);

  // Binds an AF_UNIX datagram socket at `name` (local_welcome_name, or
  // local_autobind_address for a name the kernel chooses). Error: the
  // system's reason (the name is taken, …).
  [[nodiscard]] static tl::expected<std::shared_ptr<DatagramSocket>, std::string> open_local(
      boost::asio::io_context& io, DatagramIo& datagram_io, const Endpoint& name, SocketId id,
      std::deque<Datagram>& inbox);

  DatagramSocket(boost::asio::io_context& io, DatagramIo& datagram_io, SocketId id,
                 std::deque<Datagram>& inbox);
  DatagramSocket(const DatagramSocket&) = delete;
  DatagramSocket& operator=(const DatagramSocket&) = delete;

  // The bound UDP port (0 for a local socket).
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
  // long for UDP) drop that datagram: datagrams promise nothing and the
  // match must go on. A local socket never waits for its peer: what the
  // peer's full queue does not take yet (an AF_UNIX client reads the
  // init's two dozen datagrams in batches, and until it connects its queue
  // holds net.unix.max_dgram_qlen, 10 by default) stays queued and leaves
  // when the socket turns writable; a backlog over kMaxBacklog datagrams
  // (a peer that stopped reading, whose UDP buffer would have overflowed)
  // is dropped.
  void flush();

  // The most datagrams a local socket keeps for a peer that does not read.
  static constexpr std::size_t kMaxBacklog = 1024;

  // Sends what is queued, then closes the socket; the pending wait ends
  // with operation_aborted.
  void close();

 private:
  // Opens `socket` for `local`'s family, binds it there, makes it
  // non-blocking and starts the wait-and-drain loop.
  [[nodiscard]] static tl::expected<void, boost::system::error_code> bind_and_start(
      DatagramSocket& socket, const Endpoint& local);
  void do_wait();
  void on_readable(const boost::system::error_code& error);
  // Arms one wait for writability that flushes the backlog.
  void wait_writable();

  boost::asio::generic::datagram_protocol::socket socket_;
  DatagramIo& datagram_io_;
  SocketId id_;
  std::deque<Datagram>& inbox_;
  Outbox outbox_;
  // Set once connect() succeeded.
  std::optional<Endpoint> peer_;
  // The socket is AF_UNIX: sends stop at a full peer (flush()).
  bool local_ = false;
  // A writability wait is pending.
  bool waiting_writable_ = false;
};

}  // namespace hamr::sim::net
