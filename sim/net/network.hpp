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
#include "sim/net/udp_socket.hpp"

namespace hamr::sim::net {

// All UDP sockets of one simulator: the well-known ports and one socket per
// accepted client, bound to one address (127.0.0.1 unless told otherwise).
// Received datagrams are queued and handed out by wait()/poll(), so no
// server code runs inside an Asio handler. Owns its io_context and every
// socket. Single-threaded: everything, including the handlers Asio runs
// inside wait(), happens on the caller's thread.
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

  // Sends `text` plus a NUL byte from `socket` to `to`; no-op for a closed
  // socket.
  void send(SocketId socket, const Endpoint& to, std::string_view text);

  // Sends `bytes` exactly as given (compressed datagrams carry their NUL
  // inside).
  void send_raw(SocketId socket, const Endpoint& to, std::string_view bytes);

  // Closes `socket`; datagrams already queued for it are still handed out.
  void close(SocketId socket);

  // Sleeps in the socket wait until at least one datagram is queued, an
  // Asio handler such as a signal_set ran, or `deadline` passed; then
  // returns (and removes) everything queued, oldest first.
  [[nodiscard]] std::vector<Datagram> wait(clock::TimePoint deadline);

  // Returns what is queued or readable now, without sleeping.
  [[nodiscard]] std::vector<Datagram> poll();

  // The io_context, for other handlers on the same thread (signals).
  boost::asio::io_context& context() { return io_; }

  const std::string& bind_address() const { return bind_address_; }

 private:
  std::vector<Datagram> take();

  std::string bind_address_;
  boost::asio::io_context io_;
  // Keeps run_one_until() sleeping even while no socket is open.
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::deque<Datagram> inbox_;
  std::map<SocketId, std::shared_ptr<UdpSocket>> sockets_;
  SocketId next_id_ = 1;
};

}  // namespace hamr::sim::net
