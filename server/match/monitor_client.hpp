#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/sexpr/document.hpp"
#include "server/match/frame.hpp"
#include "server/match/datagram_handshake_client.hpp"

namespace hamr::server::match {

// Why a datagram from the server is not a usable monitor message.
struct MonitorParseError {
  std::string message;
};

// Parses monitor traffic into frames. Keeps what earlier messages said
// (team names and score from `(team …)`/`(show … (tm …))`, play mode from
// `(playmode …)`/`(pm …)`) so each frame is complete. Reads each datagram
// in place into a Document whose buffers it reuses, so a frame allocates
// only what the Frame holds. Not synchronized.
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
  rcss::sexpr::Document document_;
};

// A UDP monitor client of a running RCSS server (hamr-sim or rcssserver):
// says `(dispinit version 4)` to the player port through a
// DatagramHandshakeClient, which follows the server to the port it answers
// from, and hands every show frame to the frame callback. Until the server
// answers, the dispinit is repeated every `retry`; after `attempts`
// unanswered tries the connect callback gets an error. Bad datagrams are
// counted and skipped.
//
// Ownership: shared_ptr; it listens to its own DatagramHandshakeClient, whose
// pending operations keep it alive until close().
// Thread-safety: handlers and callbacks run on the given strand; public
// methods post to it and may be called from any thread.
class MonitorClient : public std::enable_shared_from_this<MonitorClient>,
                      public DatagramHandshakeClient::Listener {
 public:
  using Executor = DatagramHandshakeClient::Executor;
  using FrameHandler = std::function<void(const Frame& frame)>;
  // Called once: with an empty string when the server answered, with the
  // reason when it never did.
  using ConnectHandler = std::function<void(const std::string& error)>;
  // The server's player port (`port`) and the dispinit's patience.
  using Options = DatagramHandshakeClient::Target;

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
  void on_answer(const tl::expected<void, DatagramHandshakeError>& answer) override;
  void on_datagram(std::string_view datagram) override;

  Executor executor_;
  std::string host_;
  DatagramHandshakeClient link_;
  MonitorParser parser_;
  FrameHandler on_frame_;
  ConnectHandler on_connect_;
  std::atomic<std::size_t> bad_datagrams_{0};
  std::atomic<std::size_t> frames_{0};
};

}  // namespace hamr::server::match
