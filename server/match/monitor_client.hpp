#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <tl/expected.hpp>

#include "server/match/frame.hpp"

namespace hamr::server::match {

// Why a datagram from the server is not a usable monitor message.
struct MonitorParseError {
  std::string message;
};

// Parses monitor traffic into frames. Keeps what earlier messages said
// (team names and score from `(team …)`/`(show … (tm …))`, play mode from
// `(playmode …)`/`(pm …)`) so each frame is complete. Not synchronized.
class MonitorParser {
 public:
  // Reads one datagram. A `(show …)` yields a frame; server_param,
  // player_param, player_type, msg, team and playmode update state and yield
  // nothing; anything unreadable is an error.
  [[nodiscard]] tl::expected<std::optional<Frame>, MonitorParseError> parse(std::string_view datagram);

 private:
  std::string left_team_;
  std::string right_team_;
  int left_score_ = 0;
  int right_score_ = 0;
  rcss::PlayMode play_mode_ = rcss::PlayMode::BeforeKickOff;
};

// A UDP monitor client of a running RCSS server (hamr-sim or rcssserver):
// sends `(dispinit version 4)` to the player port, follows the server to the
// port it answers from, and hands every show frame to the frame callback.
// Until the server answers, the dispinit is repeated every `retry`; after
// `attempts` unanswered tries the connect callback gets an error. Bad
// datagrams are counted and skipped.
//
// Ownership: shared_ptr; pending operations keep it alive until close().
// Thread-safety: handlers and callbacks run on the given strand; public
// methods post to it and may be called from any thread.
class MonitorClient : public std::enable_shared_from_this<MonitorClient> {
 public:
  using Executor = boost::asio::strand<boost::asio::io_context::executor_type>;
  using FrameHandler = std::function<void(const Frame& frame)>;
  // Called once: with an empty string when the server answered, with the
  // reason when it never did.
  using ConnectHandler = std::function<void(const std::string& error)>;

  struct Options {
    std::string host = "127.0.0.1";
    std::uint16_t port = 6000;
    std::chrono::milliseconds retry{200};
    int attempts = 50;
  };

  static std::shared_ptr<MonitorClient> create(Executor executor, Options options,
                                               FrameHandler on_frame, ConnectHandler on_connect);

  // Opens the socket and starts the dispinit handshake.
  void start();
  // Delivers the datagrams already received (the last frames of a server
  // that just exited), says `(dispbye)` and closes the socket; no callbacks
  // afterwards.
  void close();

  std::size_t bad_datagrams() const { return bad_datagrams_.load(); }
  std::size_t frames() const { return frames_.load(); }

  struct Token {};
  MonitorClient(Token, Executor executor, Options options, FrameHandler on_frame,
                ConnectHandler on_connect);

 private:
  void do_send_init();
  void do_receive();
  void on_receive(const boost::system::error_code& error, std::size_t bytes);
  void on_retry(const boost::system::error_code& error);
  void deliver(std::string_view datagram);

  Executor executor_;
  Options options_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::steady_timer retry_timer_;
  boost::asio::ip::udp::endpoint server_;
  boost::asio::ip::udp::endpoint from_;
  std::array<char, 8192> buffer_{};
  MonitorParser parser_;
  FrameHandler on_frame_;
  ConnectHandler on_connect_;
  bool connected_ = false;
  bool closed_ = false;
  int tries_ = 0;
  std::atomic<std::size_t> bad_datagrams_{0};
  std::atomic<std::size_t> frames_{0};
};

}  // namespace hamr::server::match
