#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/signal_set.hpp>
#include <tl/expected.hpp>

#include "rcss/commands/player_command.hpp"
#include "sim/clock/clock.hpp"
#include "sim/clock/time_source.hpp"
#include "sim/log/game_log.hpp"
#include "sim/log/text_log.hpp"
#include "sim/match/client.hpp"
#include "sim/match/match_result.hpp"
#include "sim/match/options.hpp"
#include "sim/net/network.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/referee/referee_listener.hpp"
#include "sim/sensors/audio.hpp"
#include "sim/sensors/see_schedule.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::match {

// The hamr-sim process minus main(): the well-known UDP ports, the client
// sessions (players with init/reconnect/bye, the trainer, online coaches,
// monitors), the clock-driven match loop that feeds client commands to the
// Simulator, sends sensor messages, shows and logs, and the end of the match
// (auto_mode game_over_wait, a stop request or a signal).
//
// Owns the World, the Simulator, the sockets, the clock and the logs. All
// work happens on the thread that calls run(); the only members safe to
// call from another thread are request_stop() and the port getters (fixed
// once create() returned). handle_signals() makes SIGINT/SIGTERM stop it.
class Server final : public referee::RefereeListener, public sensors::AudioSink {
 public:
  // Binds the three well-known ports (server::port, coach_port,
  // olcoach_port; 0 picks ephemeral ports) on options.bind_address and sets
  // up the match. `time` must outlive the server. Error: why a socket could
  // not be bound.
  [[nodiscard]] static tl::expected<std::unique_ptr<Server>, std::string> create(
      Options options, clock::TimeSource& time);

  ~Server() override;
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // From now on SIGINT and SIGTERM end run() cleanly (they are caught on
  // the server's own io_context, so no handler runs asynchronously).
  void handle_signals();

  // Runs the match until auto_mode ends it (game_over_wait cycles after
  // time_over), request_stop() or a signal (see handle_signals). Closes the
  // logs and returns the result; error: a log could not be opened or closed.
  [[nodiscard]] tl::expected<MatchResult, std::string> run();

  // Ends run() at its next wake-up. Thread-safe.
  void request_stop();

  std::uint16_t player_port() const { return player_port_; }
  std::uint16_t coach_port() const { return coach_port_; }
  std::uint16_t olcoach_port() const { return olcoach_port_; }

  // The match state; only while run() is not running.
  const world::World& world() const { return world_; }
  std::uint32_t seed() const { return seed_; }

  // --- referee::RefereeListener ---
  void announce(std::string_view message) override;
  void play_mode_changed(rcss::PlayMode mode) override;
  void score_changed() override;
  void player_type_changed(rcss::Side side, int unum, int type) override;

  // --- sensors::AudioSink ---
  void to_player(int slot, std::string_view message) override;
  void to_trainer(std::string_view message) override;
  void to_online_coach(rcss::Side side, std::string_view message) override;

 private:
  Server(Options options, clock::TimeSource& time, std::uint32_t seed);

  [[nodiscard]] tl::expected<void, std::string> open_ports();
  [[nodiscard]] tl::expected<void, std::string> open_logs();

  // --- receiving ---
  void receive(const net::Datagram& datagram);
  void receive_on_player_port(const net::Datagram& datagram);
  void receive_on_coach_port(const net::Datagram& datagram);
  void receive_on_olcoach_port(const net::Datagram& datagram);
  void receive_from_client(Client& client, std::string_view received);
  Client* client_at(net::SocketId socket, const net::Endpoint& from);
  Client* client_from(const net::Endpoint& from, Client::Kind kind);

  // --- sessions ---
  void init_player(const net::Endpoint& from, const std::string& team, double version,
                   bool goalie, std::string_view text);
  void reconnect_player(const net::Endpoint& from, const std::string& team, int unum,
                        std::string_view text);
  void init_monitor(const net::Endpoint& from, double version);
  void init_trainer(const net::Endpoint& from, double version, std::string_view text);
  void init_online_coach(const net::Endpoint& from, std::string_view text);
  Client* add_client(Client::Kind kind, const net::Endpoint& from, int version,
                     net::SocketId reply_socket);
  void send_parameters(const Client& client);
  void send_player_types_of_team(const Client& client, std::optional<rcss::Side> own_side);
  void remove_client(clock::ClientId id);
  void disconnect_slot(int slot);

  // --- commands ---
  void execute_pending_player_commands();
  void execute_player(Client& client, const Client::Pending& pending);
  void execute_player_command(Client& client, world::Player& player,
                              const rcss::commands::PlayerCommand& command);
  void execute_trainer(Client& client, std::string_view text);
  void execute_online_coach(Client& client, std::string_view text);
  // Online coach `(change_player_type UNUM goalie)` (v16+): makes the player
  // the goalie and tells every v16+ player and coach and the monitors.
  void make_goalie(Client& coach, int unum);
  void execute_monitor(Client& client, std::string_view text);
  void reply_result(const Client& client, const physics::CommandResult& result);
  std::optional<rcss::Side> side_of_team(std::string_view name) const;

  // --- the loop ---
  void wait_for_step();
  void step();
  void check_auto_mode();
  void kick_off();
  void send_cycle_messages();
  void send_think();
  bool finished() const { return finished_ || stop_requested_.load(); }
  int connected_players() const;
  // Players that joined so far (with init), connected or not any more.
  int joined_players() const;
  // How many players start the kick_off_wait count (with expected players:
  // that many joined, else that many connected):
  // hamr::expected_players, or 22 when it is not given.
  int kick_off_players() const;
  // Synch mode, hamr::expected_players given, TIME 0 before the first
  // kick-off: the next step waits because fewer than min(S, N) players are
  // connected (S the step's number, N the players expected).
  bool awaiting_players() const;
  sensors::CoachListeners coach_listeners() const;

  void send(const Client& client, std::string_view text);
  void set_compression(Client& client, int level);
  void monitor_msg_to(const Client& monitor, std::string_view text);
  void send_to_monitors(std::string_view text);
  void monitor_msg(std::string_view text);

  Options options_;
  clock::TimeSource& time_;
  std::uint32_t seed_;
  net::Network network_;
  net::SocketId player_socket_ = 0;
  net::SocketId coach_socket_ = 0;
  net::SocketId olcoach_socket_ = 0;
  std::uint16_t player_port_ = 0;
  std::uint16_t coach_port_ = 0;
  std::uint16_t olcoach_port_ = 0;

  world::World world_;
  std::unique_ptr<physics::Simulator> simulator_;
  sensors::Audio audio_;
  sensors::SeeSchedule see_schedule_;
  std::unique_ptr<clock::Clock> clock_;
  std::optional<log::GameLog> game_log_;
  std::optional<log::TextLog> text_log_;
  std::tm start_time_{};

  std::map<clock::ClientId, Client> clients_;
  clock::ClientId next_client_id_ = 1;
  std::array<std::optional<clock::ClientId>, 22> player_clients_;
  std::array<bool, 22> slot_used_{};
  std::optional<clock::ClientId> trainer_;
  std::array<std::optional<clock::ClientId>, 2> online_coaches_;

  int kick_off_wait_ = 0;
  int connect_wait_ = 0;
  int game_over_wait_ = 0;
  long async_visual_ticks_ = 0;  // send_step/4 ticks elapsed so far
  long cycles_run_ = 0;          // steps taken (the lcm clock of async sees)
  bool finished_ = false;
  std::atomic<bool> stop_requested_{false};
  std::optional<boost::asio::signal_set> signals_;
  std::string out_;  // reused message buffer
};

}  // namespace hamr::sim::match
