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
#include "sim/net/datagram_socket.hpp"

namespace hamr::sim::net {

// All sockets of one simulator: the well-known ports and one socket per
// accepted client, UDP bound to one address (127.0.0.1 unless told
// otherwise). A well-known port may also be reachable by the local
// transport (add_local_name): its SocketId then names two sockets, and a
// datagram to an AF_UNIX endpoint leaves from the local one; a client's
// socket is of its client's family.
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

  // Opens a UDP socket on `port` (0: an ephemeral port). Error: why the
  // bind failed.
  [[nodiscard]] tl::expected<SocketId, std::string> open(std::uint16_t port);

  // Opens a socket of `peer`'s family, to serve that one peer: UDP on an
  // ephemeral port, or a local socket with a name the kernel chooses.
  [[nodiscard]] tl::expected<SocketId, std::string> open_for(const Endpoint& peer);

  // Makes the UDP socket `socket` reachable by the local transport too: binds
  // an AF_UNIX socket at local_welcome_name(its port), whose datagrams are
  // handed out as `socket`'s. Error: why the bind failed (the name is taken:
  // another simulator serves this port).
  [[nodiscard]] tl::expected<void, std::string> add_local_name(SocketId socket);

  // The local UDP port of `socket` (0 if unknown or local).
  [[nodiscard]] std::uint16_t local_port(SocketId socket) const;

  // Connects `socket` to `peer` (DatagramSocket::connect): it receives only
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
  // The sockets one SocketId names: UDP, local, or a UDP well-known port
  // with its local name.
  struct Port {
    std::shared_ptr<DatagramSocket> udp;
    std::shared_ptr<DatagramSocket> local;
    // The socket that sends to and receives from `peer`'s family (null if
    // this port has none).
    [[nodiscard]] const std::shared_ptr<DatagramSocket>& serving(const Endpoint& peer) const {
      return is_local(peer) ? local : udp;
    }
  };

  std::vector<Datagram> take();
  DatagramSocket* queue_on(SocketId socket, const Endpoint& to);

  std::string bind_address_;
  boost::asio::io_context io_;
  // Keeps run_one_until() sleeping even while no socket is open.
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  DatagramIo datagram_io_;
  std::deque<Datagram> inbox_;
  std::map<SocketId, Port> sockets_;
  // Sockets with datagrams queued, in the order they got their first one
  // (held, so a socket closed meanwhile is still safe to flush: it drops).
  std::vector<std::shared_ptr<DatagramSocket>> queued_sockets_;
  // Since the last flush: the socket each destination was last sent from.
  std::map<Endpoint, DatagramSocket*> queued_routes_;
  SocketId next_id_ = 1;
};

}  // namespace hamr::sim::net
