#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

namespace hamr::server::match {

// The manager's trainer (offline coach) on a server's trainer port: `(init
// (version 19))`, then commands such as `(start)` and `(disconnect_player
// TEAM UNUM)`. hamr-sim answers on the trainer port only with
// server::coach_w_referee (or server::coach); rcssserver likewise.
// Commands given before the init reply are queued and sent after it; each
// reply line goes to the reply callback.
//
// Ownership: shared_ptr; pending operations keep it alive until close().
// Thread-safety: handlers and callbacks run on the given strand; public
// methods post to it and may be called from any thread.
class TrainerClient : public std::enable_shared_from_this<TrainerClient> {
 public:
  using Executor = boost::asio::strand<boost::asio::io_context::executor_type>;
  using ReplyHandler = std::function<void(const std::string& reply)>;

  struct Options {
    std::string host = "127.0.0.1";
    std::uint16_t port = 6001;
    std::chrono::milliseconds retry{200};
    int attempts = 50;
  };

  static std::shared_ptr<TrainerClient> create(Executor executor, Options options,
                                               ReplyHandler on_reply);

  // Opens the socket and starts the init handshake (repeated every retry
  // until answered, at most `attempts` times).
  void start();
  // Sends `command` once the server accepted the trainer.
  void send(std::string command);
  // `(disconnect_player TEAM UNUM)`.
  void disconnect_player(const std::string& team, int unum);
  // Says `(bye)` and closes; no callbacks afterwards.
  void close();

  bool connected() const { return connected_.load(); }

  struct Token {};
  TrainerClient(Token, Executor executor, Options options, ReplyHandler on_reply);

 private:
  void do_send_init();
  void do_receive();
  void on_receive(const boost::system::error_code& error, std::size_t bytes);
  void on_retry(const boost::system::error_code& error);
  void send_now(const std::string& command);

  Executor executor_;
  Options options_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::steady_timer retry_timer_;
  boost::asio::ip::udp::endpoint server_;
  boost::asio::ip::udp::endpoint from_;
  std::array<char, 8192> buffer_{};
  std::deque<std::string> pending_;
  ReplyHandler on_reply_;
  std::atomic<bool> connected_{false};
  bool closed_ = false;
  int tries_ = 0;
};

}  // namespace hamr::server::match
