#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "server/match/datagram_handshake_client.hpp"

namespace hamr::server::match {

// The manager's trainer (offline coach) on a server's trainer port: `(init
// (version 19))` through a DatagramHandshakeClient until `(init ok)`, then
// commands such as `(start)` and `(disconnect_player TEAM UNUM)`. hamr-sim
// answers on the trainer port only with server::coach_w_referee (or
// server::coach); rcssserver likewise. Commands given before the init
// reply are queued and sent after it; each reply line after it goes to the
// reply callback. The connect callback hears once how the init ended: empty
// on `(init ok)`, else the failure — `(error cannot_open_socket)`, `(error
// no_answer_from_trainer_port)`, or the server's own refusal of the init
// (its first `(error …)` datagram, e.g. `(error
// connected_offline_coach_without_coach_mode)`), after which no hello is
// repeated and queued commands are dropped.
//
// Ownership: shared_ptr; it listens to its own DatagramHandshakeClient, whose
// pending operations keep it alive until close().
// Thread-safety: handlers and callbacks run on the given strand; public
// methods post to it and may be called from any thread.
class TrainerClient : public std::enable_shared_from_this<TrainerClient>,
                      public DatagramHandshakeClient::Listener {
 public:
  using Executor = DatagramHandshakeClient::Executor;
  using ReplyHandler = std::function<void(const std::string& reply)>;
  using ConnectHandler = std::function<void(const std::string& error)>;
  // The server's trainer port (`port`) and the init's patience.
  using Options = DatagramHandshakeClient::Target;

  static std::shared_ptr<TrainerClient> create(Executor executor, Options options,
                                               ReplyHandler on_reply,
                                               ConnectHandler on_connect = {});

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
  TrainerClient(Token, Executor executor, Options options, ReplyHandler on_reply,
                ConnectHandler on_connect);

 private:
  void on_answer(const tl::expected<void, DatagramHandshakeError>& answer) override;
  void on_datagram(std::string_view datagram) override;
  // Reports the end of the init once; `error` empty for success.
  void report_connect(const std::string& error);

  Executor executor_;
  DatagramHandshakeClient link_;
  std::deque<std::string> pending_;
  ReplyHandler on_reply_;
  ConnectHandler on_connect_;
  std::atomic<bool> connected_{false};
};

}  // namespace hamr::server::match
