#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <tl/expected.hpp>

#include "sim/clock/time_source.hpp"
#include "sim/net/datagram.hpp"
#include "sim/net/datagram_io.hpp"
#include "sim/net/udp_socket.hpp"

namespace hamr::sim::net {

// All UDP sockets of one simulator: the well-known ports and one socket per
// accepted client, bound to one address (127.0.0.1 unless told otherwise).
// Received datagrams are queued and handed out by wait()/poll(), so no
// server code runs inside an Asio handler. Sent datagrams are queued too
// and leave in batches (sendmmsg) at flush(), which wait() and poll() call
// first, so a cycle's messages cost one call per socket instead of one per
// message; each destination still receives its datagrams in the order they
// were sent. Owns its io_context and every socket. Single-threaded:
// everything, including the handlers Asio runs inside wait(), happens on the
// caller's thread.
class Network {
 public:
  explicit Network(std::string bind_address = "127.0.0.1");
  ~Network();
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  // Opens a socket on `port` (0: an ephemeral port). Error: why the bind
  // failed.
  [[nodiscard]] tl::expected<SocketId, std::string> open(std::uint16_t port);

  // The local port of `socket` (0 if unknown).
  [[nodiscard]] std::uint16_t local_port(SocketId socket) const;

  // Connects `socket` to `peer` (UdpSocket::connect): it receives only
  // `peer`'s datagrams from then on and sends to it more cheaply. No-op for
  // a closed socket.
  void connect(SocketId socket, const Endpoint& peer);

  // Queues `text` plus a NUL byte to be sent from `socket` to `to` at the
  // next flush(); no-op for a closed socket.
  void send(SocketId socket, const Endpoint& to, std::string_view text);

  // Queues `bytes` exactly as given (compressed datagrams carry their NUL
  // inside).
  void send_raw(SocketId socket, const Endpoint& to, std::string_view bytes);

  // Sends everything queued, socket by socket, each socket's datagrams in
  // one sendmmsg per 32. Datagrams to one destination from two sockets
  // keep their order: queuing to `to` from another socket than the one
  // with datagrams still queued for `to` sends those first.
  void flush();

  // Sends what is queued on `socket`, then closes it; datagrams already
  // received on it are still handed out.
  void close(SocketId socket);

  // Flushes, then sleeps in the socket wait until at least one datagram is
  // received, an Asio handler such as a signal_set ran, or `deadline`
  // passed; then returns (and removes) everything received, oldest first
  // per socket.
  [[nodiscard]] std::vector<Datagram> wait(clock::TimePoint deadline);

  // Flushes, then returns what is received or readable now, without
  // sleeping.
  [[nodiscard]] std::vector<Datagram> poll();

  // The io_context, for other handlers on the same thread (signals).
  boost::asio::io_context& context() { return io_; }

  const std::string& bind_address() const { return bind_address_; }

 private:
  std::vector<Datagram> take();
  UdpSocket* queue_on(SocketId socket, const Endpoint& to);

  std::string bind_address_;
  boost::asio::io_context io_;
  // Keeps run_one_until() sleeping even while no socket is open.
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  DatagramIo datagram_io_;
  std::deque<Datagram> inbox_;
  std::map<SocketId, std::shared_ptr<UdpSocket>> sockets_;
  // Sockets with datagrams queued, in the order they got their first one.
  std::vector<SocketId> queued_sockets_;
  // Since the last flush: the socket each destination was last sent from.
  std::map<Endpoint, SocketId> queued_routes_;
  SocketId next_id_ = 1;
};

}  // namespace hamr::sim::net
