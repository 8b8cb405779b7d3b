#include "sim/match/server.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <fmt/format.h>

#include "rcss/commands/init_message.hpp"
#include "rcss/commands/monitor_command.hpp"
#include "rcss/commands/online_coach_command.hpp"
#include "rcss/commands/trainer_command.hpp"
#include "rcss/geometry/field.hpp"
#include "rcss/params/hetero_generator.hpp"
#include "rcss/sexpr/writer.hpp"
#include "sim/clock/realtime_clock.hpp"
#include "sim/clock/synchronous_clock.hpp"
#include "sim/log/show.hpp"
#include "sim/net/compression.hpp"
#include "sim/sensors/coach_visual.hpp"
#include "sim/sensors/fullstate.hpp"
#include "sim/sensors/sense_body.hpp"
#include "sim/sensors/visual.hpp"
#include "sim/world/world_factory.hpp"

namespace hamr::sim::match {

namespace cmd = rcss::commands;
using rcss::Side;

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

constexpr int kMaxPlayerVersion = 19;
constexpr int kMinPlayerVersion = 7;  // the oldest our sensor renderers speak
constexpr int kMinMonitorVersion = 3;
constexpr int kMaxMonitorVersion = 5;
// rcssserver sleeps this long in every think round at TIME 0; we hold each
// synchronous before-kick-off cycle this long while players are missing.
constexpr auto kConnectPace = std::chrono::milliseconds(50);
// How long one socket wait lasts while a step is held for a player's join.
constexpr auto kJoinWaitSlice = std::chrono::milliseconds(500);

Side side_of_slot(int slot) { return slot < 11 ? Side::Left : Side::Right; }
int unum_of_slot(int slot) { return slot % 11 + 1; }
int slot_of(Side side, int unum) { return rcss::side_index(side) * 11 + unum - 1; }

std::uint32_t draw_seed(const Options& options) {
  if (options.seed) {
    return *options.seed;
  }
  std::random_device device;
  return device();
}

world::ViewWidth to_world(cmd::ViewWidth width) {
  switch (width) {
    case cmd::ViewWidth::Narrow:
      return world::ViewWidth::Narrow;
    case cmd::ViewWidth::Wide:
      return world::ViewWidth::Wide;
    case cmd::ViewWidth::Normal:
      break;
  }
  return world::ViewWidth::Normal;
}

world::ViewQuality to_world(cmd::ViewQuality quality) {
  return quality == cmd::ViewQuality::Low ? world::ViewQuality::Low : world::ViewQuality::High;
}

std::string_view strip_terminators(std::string_view text) {
  while (!text.empty() && (text.back() == '\0' || text.back() == '\n')) {
    text.remove_suffix(1);
  }
  return text;
}

template <class T>
bool holds(const cmd::PlayerCommandParse& parse) {
  return std::any_of(parse.commands.begin(), parse.commands.end(),
                     [](const cmd::PlayerCommand& c) { return std::holds_alternative<T>(c); });
}

// rcssserver's Stadium::ballPosInfo, the answer to (check_ball).
std::string_view ball_position(const world::World& world) {
  const auto& ball = world.ball.pos;
  const auto& params = world.params;
  if (rcss::geometry::in_goal(Side::Left, ball, params.goal_width, params.ball_size)) {
    return "goal_l";
  }
  if (rcss::geometry::in_goal(Side::Right, ball, params.goal_width, params.ball_size)) {
    return "goal_r";
  }
  return rcss::geometry::in_pitch(ball) ? "in_field" : "out_of_field";
}

std::tm local_now() {
  const std::time_t now = std::time(nullptr);
  std::tm out{};
  localtime_r(&now, &out);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// Set-up

tl::expected<std::unique_ptr<Server>, std::string> Server::create(Options options,
                                                                   clock::TimeSource& time) {
  const std::uint32_t seed = draw_seed(options);
  std::unique_ptr<Server> server(new Server(std::move(options), time, seed));
  if (auto opened = server->open_ports(); !opened) {
    return tl::make_unexpected(opened.error());
  }
  return server;
}

Server::Server(Options options, clock::TimeSource& time, std::uint32_t seed)
    : options_(std::move(options)),
      time_(time),
      seed_(seed),
      network_(options_.bind_address),
      audio_(options_.server) {
  // The types come from player::random_seed when set, else from our seed;
  // the player_param message reports the seed used (rcssserver does too).
  const int type_seed = rcss::params::choose_seed(options_.player, static_cast<int>(seed_ & 0x7fffffff))
                            .value_or(static_cast<int>(seed_ & 0x7fffffff));
  options_.player.random_seed = type_seed;
  auto types = rcss::params::generate_player_types(options_.player, options_.server, type_seed);
  world_ = world::make_world(options_.server, std::move(types), seed_);
  world_.substitution_rules = world::SubstitutionRules{
      options_.player.subs_max, options_.player.pt_max, options_.player.allow_mult_default_type};
  simulator_ = std::make_unique<physics::Simulator>(world_, *this);

  const auto& params = options_.server;
  if (params.synch_mode) {
    clock_ = std::make_unique<clock::SynchronousClock>(
        std::chrono::milliseconds(options_.synch_timeout_ms));
  } else {
    clock_ = std::make_unique<clock::RealtimeClock>(
        std::chrono::milliseconds(params.simulator_step * std::max(1, params.slow_down_factor)));
  }
  kick_off_wait_ = std::max(0, params.kick_off_wait);
  connect_wait_ = std::max(0, params.connect_wait);
  game_over_wait_ = params.game_over_wait;
}

Server::~Server() = default;

tl::expected<void, std::string> Server::open_ports() {
  const auto open = [this](int port, net::SocketId& socket,
                           std::uint16_t& bound) -> tl::expected<void, std::string> {
    if (port < 0 || port > 65535) {
      return tl::make_unexpected(fmt::format("port {} out of range", port));
    }
    auto opened = network_.open(static_cast<std::uint16_t>(port));
    if (!opened) {
      return tl::make_unexpected(opened.error());
    }
    socket = *opened;
    bound = network_.local_port(socket);
    if (options_.local_sockets) {
      return network_.add_local_name(socket);
    }
    return {};
  };
  const auto& params = options_.server;
  if (auto r = open(params.port, player_socket_, player_port_); !r) {
    return r;
  }
  if (auto r = open(params.coach_port, coach_socket_, coach_port_); !r) {
    return r;
  }
  return open(params.olcoach_port, olcoach_socket_, olcoach_port_);
}

tl::expected<void, std::string> Server::open_logs() {
  start_time_ = local_now();
  if (options_.server.game_logging) {
    auto game_log = log::GameLog::open(options_.server, start_time_);
    if (!game_log) {
      return tl::make_unexpected(game_log.error());
    }
    game_log_.emplace(std::move(*game_log));
    game_log_->write_header(world_, options_.player.to_message(rcss::params::ServerParams::kMonitorVersion));
  }
  if (options_.server.text_logging) {
    auto text_log = log::TextLog::open(options_.server, start_time_);
    if (!text_log) {
      return tl::make_unexpected(text_log.error());
    }
    text_log_.emplace(std::move(*text_log));
  }
  return {};
}

// ---------------------------------------------------------------------------
// The loop

void Server::handle_signals() {
  if (signals_) {
    return;
  }
  signals_.emplace(network_.context(), SIGINT, SIGTERM);
  signals_->async_wait([this](const boost::system::error_code& error, int) {
    if (!error) {
      std::cout << "\nServer Killed. Exiting..." << std::endl;
      stop_requested_ = true;
    }
  });
}

tl::expected<MatchResult, std::string> Server::run() {
  if (auto opened = open_logs(); !opened) {
    return tl::make_unexpected(opened.error());
  }
  clock_->begin_cycle(time_.now());
  while (!finished()) {
    wait_for_step();
    if (finished()) {
      break;
    }
    step();
    if (finished()) {
      break;
    }
    send_cycle_messages();
    if (auto* synchronous = dynamic_cast<clock::SynchronousClock*>(clock_.get())) {
      // Idle cycles are paced instead of spun: waiting for players before
      // the first kick-off, and after time_over when no auto mode will end
      // the process.
      // With expected players the steps wait for their joins instead.
      const bool waiting_for_players = world_.time == 0 &&
                                       world_.play_mode == rcss::PlayMode::BeforeKickOff &&
                                       options_.expected_players == 0 &&
                                       connected_players() < 22;
      const bool pace = waiting_for_players || (world_.play_mode == rcss::PlayMode::TimeOver &&
                                                !options_.server.auto_mode);
      synchronous->set_minimum_cycle(pace ? clock::Duration(kConnectPace) : clock::Duration(0));
    }
    clock_->begin_cycle(time_.now());
    if (options_.server.synch_mode) {
      send_think();
    }
  }
  // The last cycle's messages (time_over, the final show) leave now, not
  // when the sockets close.
  network_.flush();

  MatchResult result = MatchResult::from_world(world_, seed_);
  log::CoachNames coach_names;
  for (int side = 0; side < 2; ++side) {
    if (online_coaches_[static_cast<std::size_t>(side)]) {
      coach_names[static_cast<std::size_t>(side)] =
          clients_.at(*online_coaches_[static_cast<std::size_t>(side)]).coach_name;
    }
  }
  if (game_log_) {
    auto path = game_log_->close(world_, coach_names);
    if (!path) {
      return tl::make_unexpected(path.error());
    }
    result.game_log = *path;
    game_log_.reset();
  }
  if (text_log_) {
    auto path = text_log_->close(world_, coach_names);
    if (!path) {
      return tl::make_unexpected(path.error());
    }
    result.text_log = *path;
    text_log_.reset();
  }
  return result;
}

void Server::request_stop() {
  stop_requested_ = true;
  // Wake the socket wait so run() notices at once.
  boost::asio::post(network_.context(), [] {});
}

void Server::wait_for_step() {
  auto now = time_.now();
  while (!finished() && (!clock_->step_due(now) || awaiting_players())) {
    // Held for a join: nothing is due until a datagram comes (a stop or a
    // signal wakes the wait too; the deadline only bounds it).
    const auto wake = clock_->step_due(now) ? now + kJoinWaitSlice : clock_->wake_time();
    for (const auto& datagram : network_.wait(wake)) {
      receive(datagram);
    }
    now = time_.now();
  }
  // Late arrivals of the same instant still belong to this cycle.
  for (const auto& datagram : network_.poll()) {
    receive(datagram);
  }
  if (auto* synchronous = dynamic_cast<clock::SynchronousClock*>(clock_.get());
      synchronous && synchronous->timed_out(now)) {
    for (const auto id : synchronous->waiting()) {
      const auto it = clients_.find(id);
      if (it != clients_.end()) {
        it->second.lagging = true;
        if (world_.time > 0) {
          std::cerr << "Someone missed a cycle at " << world_.time << std::endl;
        }
      }
    }
  }
}

void Server::step() {
  execute_pending_player_commands();
  simulator_->step();
  ++cycles_run_;

  // Monitors and the game log see the step's result before auto mode acts
  // on it (rcssserver's order: step, sendDisp, then checkAutoMode).
  out_.clear();
  log::render_show(out_, world_, kMaxMonitorVersion);
  for (const auto& [id, client] : clients_) {
    if (client.kind == Client::Kind::Monitor) {
      if (client.version >= kMaxMonitorVersion) {
        send(client, out_);
      } else {
        std::string frame;
        log::render_show(frame, world_, client.version);
        send(client, frame);
      }
    }
  }
  if (game_log_) {
    game_log_->record_step(world_);
  }
  // rcssserver clears the per-cycle state bits right after the show.
  simulator_->finish_cycle();
  check_auto_mode();
}

void Server::check_auto_mode() {
  const auto& params = options_.server;
  if (!params.auto_mode) {
    return;
  }
  const int regular_time = params.half_time_cycles() * params.nr_normal_halfs +
                           params.extra_half_time_cycles() * params.nr_extra_halfs;
  if (world_.play_mode == rcss::PlayMode::BeforeKickOff && world_.time < regular_time) {
    const int in = options_.expected_players > 0 ? joined_players() : connected_players();
    if (in >= kick_off_players() || world_.time > 0) {
      if (kick_off_wait_ > 0) {
        --kick_off_wait_;
      }
    } else if (connect_wait_ > 0) {
      --connect_wait_;
    }
    if (kick_off_wait_ <= 0 || connect_wait_ <= 0) {
      kick_off();
    }
  } else {
    kick_off_wait_ = std::max(0, params.kick_off_wait);
    connect_wait_ = std::max(0, params.connect_wait);
  }

  if (world_.play_mode == rcss::PlayMode::TimeOver) {
    if (game_over_wait_ > 0) {
      --game_over_wait_;
    }
    if (game_over_wait_ <= 0) {
      std::cout << "\nGame Over. Exiting..." << std::endl;
      finished_ = true;
    }
  } else {
    game_over_wait_ = params.game_over_wait;
  }
}

void Server::kick_off() {
  // The match proper starts from the seed's random state and with every
  // player's see counter at zero, however many before-kick-off cycles the
  // clients took to connect: the same seed and the same commands then give
  // the same match.
  if (!world_.kicked_off) {
    world_.rng.seed(seed_);
    for (int slot = 0; slot < 22; ++slot) {
      see_schedule_.reset(slot);
    }
  }
  simulator_->kick_off();
}

void Server::send_cycle_messages() {
  const auto& params = options_.server;
  // sense_body (+ fullstate) to every player, then the queued hears.
  for (int slot = 0; slot < 22; ++slot) {
    const auto& id = player_clients_[static_cast<std::size_t>(slot)];
    if (!id) {
      continue;
    }
    const Client& client = clients_.at(*id);
    const world::Player& player = world_.players[static_cast<std::size_t>(slot)];
    out_.clear();
    sensors::render_sense_body(out_, world_, player);
    send(client, out_);
    if ((player.side == Side::Left && params.fullstate_l) ||
        (player.side == Side::Right && params.fullstate_r)) {
      out_.clear();
      sensors::render_fullstate(out_, world_, player);
      send(client, out_);
    }
  }
  audio_.new_cycle(world_, world_.rng, *this);

  // Visuals. Synch-see players get theirs once per cycle; async players at
  // each send_step/4 tick that fell into this cycle. The ticks are counted
  // on the simulator's own time line, so a synchronous match (and a slow
  // real-time cycle) sees exactly as many as rcssserver's lcm timer gives.
  const double tick = std::max(1.0, params.send_step * 0.25);
  const long ticks_now =
      static_cast<long>(std::floor(static_cast<double>(cycles_run_) * params.simulator_step / tick));
  const long async_ticks = ticks_now - async_visual_ticks_;
  async_visual_ticks_ = ticks_now;
  for (int slot = 0; slot < 22; ++slot) {
    const auto& id = player_clients_[static_cast<std::size_t>(slot)];
    if (!id) {
      continue;
    }
    const Client& client = clients_.at(*id);
    const world::Player& player = world_.players[static_cast<std::size_t>(slot)];
    const long questions = player.synch_see ? 1 : async_ticks;
    for (long i = 0; i < questions; ++i) {
      if (see_schedule_.is_see_due(slot, player)) {
        out_.clear();
        sensors::render_see(out_, world_, player, world_.rng);
        send(client, out_);
      }
    }
  }

  // Coach visuals every send_vi_step (one cycle by default).
  const int vi_cycles = std::max(1, params.send_vi_step / std::max(1, params.simulator_step));
  if (cycles_run_ % vi_cycles == 0) {
    for (const auto& [id, client] : clients_) {
      if (!client.eye) {
        continue;
      }
      out_.clear();
      if (client.kind == Client::Kind::Trainer) {
        sensors::render_see_global(out_, world_, client.version, std::nullopt);
      } else if (client.kind == Client::Kind::OnlineCoach) {
        sensors::render_see_global(out_, world_, client.version, client.side);
      } else {
        continue;
      }
      send(client, out_);
    }
  }
  if (game_log_) {
    game_log_->flush();
  }
}

void Server::send_think() {
  for (auto& [id, client] : clients_) {
    const bool waits = (client.kind == Client::Kind::Player) ||
                       ((client.kind == Client::Kind::Trainer ||
                         client.kind == Client::Kind::OnlineCoach) &&
                        client.eye);
    if (!waits) {
      continue;
    }
    send(client, "(think)");
    if (!client.lagging) {
      clock_->expect(id);
    }
  }
}

int Server::connected_players() const {
  return static_cast<int>(std::count_if(player_clients_.begin(), player_clients_.end(),
                                        [](const auto& id) { return id.has_value(); }));
}

int Server::joined_players() const {
  return static_cast<int>(std::count(slot_used_.begin(), slot_used_.end(), true));
}

int Server::kick_off_players() const {
  return options_.expected_players > 0 ? options_.expected_players : 22;
}

bool Server::awaiting_players() const {
  if (!options_.server.synch_mode || options_.expected_players == 0 || world_.kicked_off ||
      world_.time != 0 || world_.play_mode != rcss::PlayMode::BeforeKickOff) {
    return false;
  }
  // Players that joined, not those still connected: one taken off before
  // the kick-off (a kill) must not hold the match for good.
  const long step = cycles_run_ + 1;
  return joined_players() < std::min<long>(step, options_.expected_players);
}

sensors::CoachListeners Server::coach_listeners() const {
  sensors::CoachListeners listeners;
  if (trainer_) {
    const Client& trainer = clients_.at(*trainer_);
    listeners.trainer_connected = true;
    listeners.trainer_ear = trainer.ear;
    listeners.trainer_version = trainer.version;
  }
  for (std::size_t side = 0; side < 2; ++side) {
    if (online_coaches_[side]) {
      listeners.online_coach_connected[side] = true;
      listeners.online_coach_version[side] = clients_.at(*online_coaches_[side]).version;
    }
  }
  return listeners;
}

// ---------------------------------------------------------------------------
// Receiving

void Server::receive(const net::Datagram& datagram) {
  if (datagram.socket == player_socket_) {
    receive_on_player_port(datagram);
  } else if (datagram.socket == coach_socket_) {
    receive_on_coach_port(datagram);
  } else if (datagram.socket == olcoach_socket_) {
    receive_on_olcoach_port(datagram);
  } else if (Client* client = client_at(datagram.socket, datagram.from)) {
    receive_from_client(*client, datagram.text);
  }
}

Client* Server::client_at(net::SocketId socket, const net::Endpoint& from) {
  for (auto& [id, client] : clients_) {
    if (client.socket == socket) {
      // A client's socket serves that client only (rcssserver connects it).
      return client.endpoint == from ? &client : nullptr;
    }
  }
  return nullptr;
}

Client* Server::client_from(const net::Endpoint& from, Client::Kind kind) {
  for (auto& [id, client] : clients_) {
    if (client.endpoint == from && client.kind == kind) {
      return &client;
    }
  }
  return nullptr;
}

void Server::receive_from_client(Client& client, std::string_view received) {
  std::string inflated;
  std::string_view text = received;
  if (client.compression >= 0) {
    auto plain = net::decompress(received);
    if (!plain) {
      return;  // not compressed although it should be: ignored
    }
    inflated = std::move(*plain);
    text = inflated;
  }
  client.lagging = false;
  switch (client.kind) {
    case Client::Kind::Player: {
      if (client.version >= 8 && (text.empty() || text.back() != '\0')) {
        send(client, "(warning message_not_null_terminated)");
      }
      Client::Pending pending{std::string(strip_terminators(text)), {}};
      pending.parse = cmd::parse_player_commands(pending.text);
      // (done) and (bye) end this client's part of the cycle at once; the
      // commands themselves wait for the step.
      if (holds<cmd::Done>(pending.parse) || holds<cmd::Bye>(pending.parse)) {
        clock_->done(client.id);
      }
      client.pending.push_back(std::move(pending));
      break;
    }
    case Client::Kind::Trainer:
      execute_trainer(client, strip_terminators(text));
      break;
    case Client::Kind::OnlineCoach:
      execute_online_coach(client, strip_terminators(text));
      break;
    case Client::Kind::Monitor:
      execute_monitor(client, strip_terminators(text));
      break;
  }
}

void Server::receive_on_player_port(const net::Datagram& datagram) {
  Client* known = client_from(datagram.from, Client::Kind::Player);
  if (known == nullptr) {
    known = client_from(datagram.from, Client::Kind::Monitor);
  }
  if (known != nullptr) {
    if (known->enforce_dedicated_port) {
      send(*known, "(error only_init_allowed_on_init_port)");
    } else {
      receive_from_client(*known, datagram.text);
    }
    return;
  }
  const std::string_view text = strip_terminators(datagram.text);
  auto init = cmd::parse_player_port_init(text);
  if (!init) {
    network_.send(player_socket_, datagram.from, init.error().reply());
    return;
  }
  std::visit(Overloaded{
                 [&](const cmd::PlayerInit& p) {
                   init_player(datagram.from, p.team, p.version, p.goalie, text);
                 },
                 [&](const cmd::PlayerReconnect& r) {
                   reconnect_player(datagram.from, r.team, r.unum, text);
                 },
                 [&](const cmd::MonitorInit& m) { init_monitor(datagram.from, m.version); },
             },
             *init);
}

void Server::receive_on_coach_port(const net::Datagram& datagram) {
  const auto& params = options_.server;
  if (!params.coach && !params.coach_w_referee) {
    network_.send(coach_socket_, datagram.from,
                  "(error connected_offline_coach_without_coach_mode)");
    return;
  }
  if (Client* known = client_from(datagram.from, Client::Kind::Trainer)) {
    if (known->enforce_dedicated_port) {
      send(*known, "(error only_init_allowed_on_init_port)");
    } else {
      receive_from_client(*known, datagram.text);
    }
    return;
  }
  if (trainer_) {
    network_.send(coach_socket_, datagram.from, "(error already_have_offline_coach)");
    return;
  }
  const std::string_view text = strip_terminators(datagram.text);
  auto init = cmd::parse_trainer_init(text);
  if (!init) {
    network_.send(coach_socket_, datagram.from, init.error().reply());
    return;
  }
  if (*init) {
    init_trainer(datagram.from, (*init)->version, text);
    return;
  }
  // Not an init: rcssserver connects a v3 trainer, kicks off and executes
  // the datagram as a trainer command.
  Client* trainer = add_client(Client::Kind::Trainer, datagram.from, 3, coach_socket_);
  if (trainer != nullptr) {
    trainer_ = trainer->id;
    kick_off();
    execute_trainer(*trainer, text);
  }
}

void Server::receive_on_olcoach_port(const net::Datagram& datagram) {
  if (Client* known = client_from(datagram.from, Client::Kind::OnlineCoach)) {
    if (known->enforce_dedicated_port) {
      send(*known, "(error only_init_allowed_on_init_port)");
    } else {
      receive_from_client(*known, datagram.text);
    }
    return;
  }
  init_online_coach(datagram.from, strip_terminators(datagram.text));
}

// ---------------------------------------------------------------------------
// Sessions

Client* Server::add_client(Client::Kind kind, const net::Endpoint& from, int version,
                           net::SocketId reply_socket) {
  auto socket = network_.open_for(from);
  if (!socket) {
    network_.send(reply_socket, from, "(error connection_failed)");
    return nullptr;
  }
  // The socket serves this client only, as rcssserver's connected one does
  // (client_at ignores anyone else anyway).
  network_.connect(*socket, from);
  Client client;
  client.id = next_client_id_++;
  client.kind = kind;
  client.socket = *socket;
  client.endpoint = from;
  client.version = version;
  auto [it, inserted] = clients_.emplace(client.id, std::move(client));
  return &it->second;
}

std::optional<Side> Server::side_of_team(std::string_view name) const {
  for (const Side side : {Side::Left, Side::Right}) {
    if (!world_.team(side).name.empty() && world_.team(side).name == name) {
      return side;
    }
  }
  return std::nullopt;
}

void Server::send_parameters(const Client& client) {
  const int version = client.kind == Client::Kind::Monitor
                          ? rcss::params::ServerParams::kMonitorVersion
                          : client.version;
  send(client, world_.params.to_message(version));
  send(client, options_.player.to_message(version));
  for (const auto& type : world_.player_types) {
    send(client, type.to_message(version));
  }
}

void Server::send_player_types_of_team(const Client& client, std::optional<Side> own_side) {
  for (int slot = 0; slot < 22; ++slot) {
    const world::Player& player = world_.players[static_cast<std::size_t>(slot)];
    if (!player.connected || player.type == 0) {
      continue;
    }
    if (own_side && player.side == *own_side) {
      send(client, fmt::format("(change_player_type {} {})", player.unum, player.type));
    } else {
      send(client, fmt::format("(change_player_type {})", player.unum));
    }
  }
}

void Server::init_player(const net::Endpoint& from, const std::string& team, double version,
                         bool goalie, std::string_view text) {
  const auto& params = options_.server;
  if ((!params.fixed_teamname_l.empty() && params.fixed_teamname_l == team) ||
      (!params.fixed_teamname_r.empty() && params.fixed_teamname_r == team)) {
    network_.send(player_socket_, from, "(error conflict_with_fixed_teamname)");
    return;
  }
  std::optional<Side> side = side_of_team(team);
  if (!side) {
    if (world_.team(Side::Left).name.empty()) {
      side = Side::Left;
    } else if (world_.team(Side::Right).name.empty()) {
      side = Side::Right;
    } else {
      network_.send(player_socket_, from, "(error no_more_team)");
      return;
    }
  }
  const int protocol = static_cast<int>(version);
  // Uniform numbers go in connection order and are not reused after a bye
  // (the client must reconnect), as rcssserver's Team::newPlayer does.
  int unum = 0;
  for (int u = 1; u <= 11; ++u) {
    if (!slot_used_[static_cast<std::size_t>(slot_of(*side, u))]) {
      unum = u;
      break;
    }
  }
  bool goalie_taken = false;
  for (int u = 1; u <= 11; ++u) {
    const auto& p = world_.player(*side, u);
    goalie_taken = goalie_taken || (p.connected && p.goalie);
  }
  if (unum == 0 || (goalie && goalie_taken) || protocol < kMinPlayerVersion ||
      protocol > kMaxPlayerVersion) {
    network_.send(player_socket_, from,
                  "(error no_more_player_or_goalie_or_illegal_client_version)");
    return;
  }
  Client* client = add_client(Client::Kind::Player, from, protocol, player_socket_);
  if (client == nullptr) {
    return;
  }
  world_.team(*side).name = team;
  const int slot = slot_of(*side, unum);
  slot_used_[static_cast<std::size_t>(slot)] = true;
  client->slot = slot;
  client->enforce_dedicated_port = version >= 8.0;
  player_clients_[static_cast<std::size_t>(slot)] = client->id;
  world::Player& player = world::connect_player(world_, *side, unum, goalie, protocol);
  audio_.reset_listener(slot);
  see_schedule_.reset(slot);

  send(*client, fmt::format("(init {} {} {})", rcss::side_char(*side), unum,
                            rcss::to_string(world_.play_mode)));
  send_parameters(*client);
  send_player_types_of_team(*client, *side);
  if (protocol >= 18) {
    player.synch_see = true;
    send(*client, "(ok synch_see)");
  }
  std::cout << "A new (v" << protocol << ") player (" << team << ' ' << unum << ") connected."
            << std::endl;
  if (text_log_) {
    text_log_->recv_player(world_, player, text);
  }
}

void Server::reconnect_player(const net::Endpoint& from, const std::string& team, int unum,
                              std::string_view text) {
  if (world_.play_mode == rcss::PlayMode::PlayOn) {
    network_.send(player_socket_, from, "(error cannot_reconnect_while_playon)");
    return;
  }
  const auto side = side_of_team(team);
  if (!side || unum < 1 || unum > 11) {
    network_.send(player_socket_, from, "(error no_such_team_or_player)");
    return;
  }
  const int slot = slot_of(*side, unum);
  world::Player& old = world_.players[static_cast<std::size_t>(slot)];
  if (old.sent_off) {
    network_.send(player_socket_, from, "(error red_carded_player)");
    return;
  }
  // The old protocol version stays; a slot never used runs at version 3,
  // which our sensors cannot serve.
  const int protocol = slot_used_[static_cast<std::size_t>(slot)] ? old.version : 3;
  if (protocol < kMinPlayerVersion) {
    network_.send(player_socket_, from, "(error illegal_client_version)");
    return;
  }
  if (player_clients_[static_cast<std::size_t>(slot)]) {
    remove_client(*player_clients_[static_cast<std::size_t>(slot)]);
  }
  Client* client = add_client(Client::Kind::Player, from, protocol, player_socket_);
  if (client == nullptr) {
    return;
  }
  slot_used_[static_cast<std::size_t>(slot)] = true;
  client->slot = slot;
  client->enforce_dedicated_port = protocol >= 8;
  player_clients_[static_cast<std::size_t>(slot)] = client->id;
  const bool goalie = old.goalie;
  world::Player& player = world::connect_player(world_, *side, unum, goalie, protocol);
  audio_.reset_listener(slot);
  see_schedule_.reset(slot);

  send(*client,
       fmt::format("(reconnect {} {})", rcss::side_char(*side), rcss::to_string(world_.play_mode)));
  send_parameters(*client);
  send_player_types_of_team(*client, *side);
  if (protocol >= 18) {
    player.synch_see = true;
    send(*client, "(ok synch_see)");
  }
  std::cout << "A player (" << team << ' ' << unum << ") reconnected." << std::endl;
  if (text_log_) {
    text_log_->recv_player(world_, player, text);
  }
}

void Server::init_monitor(const net::Endpoint& from, double version) {
  const auto& params = options_.server;
  int monitors = 0;
  for (const auto& [id, client] : clients_) {
    monitors += client.kind == Client::Kind::Monitor ? 1 : 0;
  }
  if (params.max_monitors > 0 && monitors >= params.max_monitors) {
    network_.send(player_socket_, from, "(error no_more_monitor)");
    return;
  }
  // Versions 1 and 2 are rcssserver's binary structs, negative ones JSON:
  // neither is served here.
  const int protocol = static_cast<int>(version);
  if (version < kMinMonitorVersion) {
    network_.send(player_socket_, from, "(error illegal_client_version)");
    return;
  }
  Client* client = add_client(Client::Kind::Monitor, from,
                              std::min(protocol, kMaxMonitorVersion), player_socket_);
  if (client == nullptr) {
    return;
  }
  client->enforce_dedicated_port = true;
  std::cout << "A new (v" << protocol << ") monitor connected." << std::endl;
  send_parameters(*client);
}

void Server::init_trainer(const net::Endpoint& from, double version, std::string_view text) {
  Client* client = add_client(Client::Kind::Trainer, from, static_cast<int>(version), coach_socket_);
  if (client == nullptr) {
    return;
  }
  trainer_ = client->id;
  client->enforce_dedicated_port = version >= 8.0;
  send(*client, "(init ok)");
  send_parameters(*client);
  std::cout << "A new (v" << client->version << ") offline coach connected." << std::endl;
  if (text_log_) {
    text_log_->recv_trainer(world_, text);
  }
}

void Server::init_online_coach(const net::Endpoint& from, std::string_view text) {
  auto init = cmd::parse_online_coach_init(text);
  if (!init) {
    network_.send(olcoach_socket_, from, init.error().reply());
    return;
  }
  const auto side = side_of_team(init->team);
  if (!side) {
    network_.send(olcoach_socket_, from, "(error no_such_team)");
    return;
  }
  if (online_coaches_[static_cast<std::size_t>(rcss::side_index(*side))]) {
    network_.send(olcoach_socket_, from, "(error already_have_coach)");
    return;
  }
  const int protocol = static_cast<int>(init->version);
  if (protocol < 5 || protocol > kMaxPlayerVersion) {
    network_.send(olcoach_socket_, from, "(error illegal_client_version)");
    return;
  }
  Client* client = add_client(Client::Kind::OnlineCoach, from, protocol, olcoach_socket_);
  if (client == nullptr) {
    return;
  }
  client->side = *side;
  client->coach_name = init->coach_name;
  client->enforce_dedicated_port = protocol >= 8;
  online_coaches_[static_cast<std::size_t>(rcss::side_index(*side))] = client->id;
  send(*client, fmt::format("(init {} ok)", rcss::side_char(*side)));
  send_parameters(*client);
  send_player_types_of_team(*client, *side);
  if (protocol >= 8) {
    for (const auto& id : player_clients_) {
      if (!id) {
        continue;
      }
      const Client& player = clients_.at(*id);
      if (side_of_slot(player.slot) == *side) {
        send(*client, fmt::format("(clang (ver (p \"{}\" {}) {} {}))", init->team,
                                  unum_of_slot(player.slot), player.clang_min, player.clang_max));
      }
    }
  }
  std::cout << "A new (v" << protocol << ") online coach (" << init->team << ") connected."
            << std::endl;
  if (text_log_) {
    text_log_->recv_online_coach(world_, *side, text);
  }
}

void Server::remove_client(clock::ClientId id) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) {
    return;
  }
  Client& client = it->second;
  switch (client.kind) {
    case Client::Kind::Player:
      player_clients_[static_cast<std::size_t>(client.slot)].reset();
      world::disconnect_player(world_, side_of_slot(client.slot), unum_of_slot(client.slot));
      break;
    case Client::Kind::Trainer:
      trainer_.reset();
      break;
    case Client::Kind::OnlineCoach:
      online_coaches_[static_cast<std::size_t>(rcss::side_index(client.side))].reset();
      break;
    case Client::Kind::Monitor:
      std::cout << "A monitor disconnected" << std::endl;
      break;
  }
  clock_->done(id);
  network_.close(client.socket);
  clients_.erase(it);
}

void Server::disconnect_slot(int slot) {
  if (const auto id = player_clients_[static_cast<std::size_t>(slot)]) {
    remove_client(*id);
  }
}

// ---------------------------------------------------------------------------
// Player commands

void Server::execute_pending_player_commands() {
  std::vector<clock::ClientId> order;
  for (const auto& id : player_clients_) {
    if (id && !clients_.at(*id).pending.empty()) {
      order.push_back(*id);
    }
  }
  // rcssserver shuffles its clients before reading them; from the match's
  // generator, so the same seed and commands give the same match.
  std::shuffle(order.begin(), order.end(), world_.rng);
  for (const auto id : order) {
    auto it = clients_.find(id);
    if (it == clients_.end()) {
      continue;
    }
    std::vector<Client::Pending> pending = std::move(it->second.pending);
    it->second.pending.clear();
    for (const auto& one : pending) {
      it = clients_.find(id);
      if (it == clients_.end()) {
        break;  // a bye in an earlier datagram
      }
      execute_player(it->second, one);
    }
  }
}

void Server::execute_player(Client& client, const Client::Pending& pending) {
  const clock::ClientId id = client.id;
  world::Player& player = world_.players[static_cast<std::size_t>(client.slot)];
  if (text_log_) {
    text_log_->recv_player(world_, player, pending.text);
  }
  for (const auto& command : pending.parse.commands) {
    if (!clients_.contains(id)) {
      return;
    }
    execute_player_command(client, player, command);
  }
  if (pending.parse.error && clients_.contains(id)) {
    send(client, pending.parse.error->reply());
  }
}

void Server::reply_result(const Client& client, const physics::CommandResult& result) {
  if (!result.error.empty()) {
    send(client, fmt::format("(error {})", result.error));
  }
  if (!result.warning.empty()) {
    send(client, fmt::format("(warning {})", result.warning));
  }
}

void Server::execute_player_command(Client& client, world::Player& player,
                                    const cmd::PlayerCommand& command) {
  physics::Simulator& sim = *simulator_;
  const auto resolve = [&](const cmd::TeamRef& team) -> std::optional<Side> {
    switch (team.selector) {
      case cmd::TeamSelector::Our:
        return player.side;
      case cmd::TeamSelector::Opp:
        return rcss::opposite(player.side);
      case cmd::TeamSelector::Left:
        return Side::Left;
      case cmd::TeamSelector::Right:
        return Side::Right;
      case cmd::TeamSelector::Named:
        return side_of_team(team.name);
    }
    return std::nullopt;
  };
  std::visit(
      Overloaded{
          [&](const cmd::Dash& c) {
            reply_result(client, sim.dash(player, c.power, c.direction.value_or(0.0)));
          },
          [&](const cmd::BipedalDash& c) {
            const auto leg = [](const std::optional<cmd::LegDash>& l)
                -> std::optional<physics::LegDashCommand> {
              if (!l) {
                return std::nullopt;
              }
              return physics::LegDashCommand{l->power, l->direction};
            };
            reply_result(client, sim.dash_legs(player, leg(c.left), leg(c.right)));
          },
          [&](const cmd::Turn& c) { reply_result(client, sim.turn(player, c.moment)); },
          [&](const cmd::TurnNeck& c) { reply_result(client, sim.turn_neck(player, c.moment)); },
          [&](const cmd::Kick& c) { reply_result(client, sim.kick(player, c.power, c.direction)); },
          [&](const cmd::LongKick&) {},
          [&](const cmd::Tackle& c) {
            reply_result(client, sim.tackle(player, c.direction, c.foul.value_or(false)));
          },
          [&](const cmd::Catch& c) { reply_result(client, sim.catch_ball(player, c.direction)); },
          [&](const cmd::Move& c) { reply_result(client, sim.move(player, c.x, c.y)); },
          [&](const cmd::Say& c) {
            if (c.message.size() > static_cast<std::size_t>(world_.params.say_msg_size)) {
              return;  // rcssserver drops long messages silently
            }
            reply_result(client, sim.say(player));
            audio_.player_say(world_, player, c.message, coach_listeners(), *this);
          },
          [&](const cmd::AttentionTo& c) {
            if (!c.target) {
              reply_result(client, sim.attentionto_off(player));
            } else if (const auto side = resolve(c.target->team)) {
              reply_result(client, sim.attentionto(player, *side, c.target->unum));
            }
          },
          [&](const cmd::ChangeView& c) {
            reply_result(client,
                         sim.change_view(player, to_world(c.width),
                                         to_world(c.quality.value_or(cmd::ViewQuality::High))));
          },
          [&](const cmd::PointTo& c) {
            reply_result(client, c.target
                                     ? sim.pointto(player, c.target->distance, c.target->direction)
                                     : sim.pointto_off(player));
          },
          [&](const cmd::ChangeFocus& c) {
            reply_result(client,
                         sim.change_focus(player, c.distance_moment, c.direction_moment));
          },
          [&](const cmd::Ear& c) {
            std::optional<Side> side;
            if (c.team) {
              side = resolve(*c.team);
              if (!side) {
                send(client, fmt::format("(error no team with name {})", c.team->name));
                return;
              }
            }
            const bool complete = !c.mode || *c.mode == cmd::EarMode::Complete;
            const bool partial = !c.mode || *c.mode == cmd::EarMode::Partial;
            audio_.set_ear(client.slot, c.on, side, complete, partial);
          },
          [&](const cmd::SynchSee&) {
            player.synch_see = true;
            send(client, "(ok synch_see)");
          },
          [&](const cmd::GaussianSee&) {
            player.gaussian_see = true;
            send(client, "(ok gaussian_see)");
          },
          [&](const cmd::SenseBody&) {
            std::string body;
            sensors::render_sense_body(body, world_, player);
            send(client, body);
          },
          [&](const cmd::Score&) {
            send(client, fmt::format("(score {} {} {})", world_.time,
                                     world_.team(player.side).score,
                                     world_.team(rcss::opposite(player.side)).score));
          },
          [&](const cmd::Clang& c) {
            client.clang_min = c.min;
            client.clang_max = c.max;
            audio_.set_clang_range(client.slot, c.min, c.max);
            send(client, fmt::format("(ok clang (ver {} {}))", c.min, c.max));
            if (const auto coach = online_coaches_[static_cast<std::size_t>(
                    rcss::side_index(player.side))]) {
              send(clients_.at(*coach),
                   fmt::format("(clang (ver (p \"{}\" {}) {} {}))", world_.team(player.side).name,
                               player.unum, c.min, c.max));
            }
          },
          [&](const cmd::Compression& c) { set_compression(client, c.level); },
          [&](const cmd::Done&) {},
          [&](const cmd::Bye&) { remove_client(client.id); },
      },
      command);
}

// ---------------------------------------------------------------------------
// Trainer, online coach and monitor commands

void Server::execute_trainer(Client& client, std::string_view text) {
  if (text_log_) {
    text_log_->recv_trainer(world_, text);
  }
  auto parsed = cmd::parse_trainer_command(text);
  if (!parsed) {
    send(client, parsed.error().reply());
    return;
  }
  const auto find_player = [&](const std::string& team, int unum) -> world::Player* {
    const auto side = side_of_team(team);
    if (!side) {
      send(client, "(warning no_team_found)");
      return nullptr;
    }
    world::Player& player = world_.player(*side, unum);
    if (!player.connected) {
      send(client, "(warning no_such_player)");
      return nullptr;
    }
    return &player;
  };
  std::visit(
      Overloaded{
          [&](const cmd::Start&) {
            kick_off();
            send(client, "(ok start)");
          },
          [&](const cmd::ChangeMode& c) {
            simulator_->change_play_mode(c.mode);
            send(client, "(ok change_mode)");
          },
          [&](const cmd::MoveBall& c) {
            const Eigen::Vector2d vel(c.vx.value_or(0.0), c.vy.value_or(0.0));
            simulator_->move_ball(Eigen::Vector2d(c.x, c.y), vel);
            send(client, "(ok move)");
          },
          [&](const cmd::MovePlayer& c) {
            if (world::Player* player = find_player(c.team, c.unum)) {
              std::optional<Eigen::Vector2d> vel;
              if (c.vx && c.vy) {
                vel = Eigen::Vector2d(*c.vx, *c.vy);
              }
              simulator_->move_player(*player, Eigen::Vector2d(c.x, c.y), c.direction, vel);
              send(client, "(ok move)");
            }
          },
          [&](const cmd::Look&) {
            std::string look;
            sensors::render_look(look, world_, client.version, std::nullopt);
            send(client, look);
          },
          [&](const cmd::Eye& c) {
            client.eye = c.on;
            send(client, c.on ? "(ok eye on)" : "(ok eye off)");
          },
          [&](const cmd::TrainerEar& c) {
            client.ear = c.on;
            send(client, c.on ? "(ok ear on)" : "(ok ear off)");
          },
          [&](const cmd::TeamNames&) {
            std::string names = "(ok team_names";
            for (const Side side : {Side::Left, Side::Right}) {
              if (!world_.team(side).name.empty()) {
                names += fmt::format(" (team {} {})", rcss::side_char(side), world_.team(side).name);
              }
            }
            send(client, names + ")");
          },
          [&](const cmd::CheckBall&) {
            send(client, fmt::format("(ok check_ball {} {})", world_.time, ball_position(world_)));
          },
          [&](const cmd::Recover&) {
            simulator_->recover();
            send(client, "(ok recover)");
          },
          [&](const cmd::TrainerSay& c) {
            audio_.trainer_say(world_, c.message, coach_listeners(), *this);
            send(client, "(ok say)");
          },
          [&](const cmd::TrainerChangePlayerType& c) {
            const auto side = side_of_team(c.team);
            if (!side) {
              send(client, "(warning no_team_found)");
              return;
            }
            if (auto done = simulator_->substitute(*side, c.unum, c.type, false); !done) {
              const bool is_error = done.error() == "out_of_range_player_type";
              send(client, fmt::format("({} {})", is_error ? "error" : "warning", done.error()));
              return;
            }
            send(client,
                 fmt::format("(ok change_player_type {} {} {})", c.team, c.unum, c.type));
          },
          [&](const cmd::DisconnectPlayer& c) {
            if (find_player(c.team, c.unum) != nullptr) {
              disconnect_slot(slot_of(*side_of_team(c.team), c.unum));
              send(client, fmt::format("(ok disconnect_player {} {})", c.team, c.unum));
            }
          },
          [&](const cmd::Done&) { clock_->done(client.id); },
          [&](const cmd::Compression& c) { set_compression(client, c.level); },
      },
      *parsed);
}

void Server::execute_online_coach(Client& client, std::string_view text) {
  if (text_log_) {
    text_log_->recv_online_coach(world_, client.side, text);
  }
  auto parsed = cmd::parse_online_coach_command(text);
  if (!parsed) {
    send(client, parsed.error().reply());
    return;
  }
  std::visit(
      Overloaded{
          [&](const cmd::Look&) {
            std::string look;
            sensors::render_look(look, world_, client.version, client.side);
            send(client, look);
          },
          [&](const cmd::CheckBall&) {
            send(client, fmt::format("(ok check_ball {} {})", world_.time, ball_position(world_)));
          },
          [&](const cmd::TeamNames&) {
            std::string names = "(ok team_names";
            for (const Side side : {Side::Left, Side::Right}) {
              if (!world_.team(side).name.empty()) {
                names += fmt::format(" (team {} {})", rcss::side_char(side), world_.team(side).name);
              }
            }
            send(client, names + ")");
          },
          [&](const cmd::Eye& c) {
            client.eye = c.on;
            send(client, c.on ? "(ok eye on)" : "(ok eye off)");
          },
          [&](const cmd::CoachSay& c) {
            // Without the CLANG windows and delays of §8.2: said at once.
            audio_.online_coach_say(world_, client.side, rcss::sexpr::write(c.message), 1,
                                    coach_listeners(), *this);
            send(client, "(ok say)");
          },
          [&](const cmd::CoachChangePlayerType& c) {
            if (!c.type) {
              make_goalie(client, c.unum);
              return;
            }
            if (auto done = simulator_->substitute(client.side, c.unum, *c.type, true); !done) {
              const bool is_error = done.error() == "out_of_range_player_type";
              send(client, fmt::format("({} {})", is_error ? "error" : "warning", done.error()));
              return;
            }
            send(client, fmt::format("(ok change_player_type {} {})", c.unum, *c.type));
          },
          [&](const cmd::TeamGraphic& c) {
            send(client, fmt::format("(ok team_graphic {} {})", c.x, c.y));
          },
          [&](const cmd::Compression& c) { set_compression(client, c.level); },
          [&](const cmd::Done&) { clock_->done(client.id); },
          [&](const cmd::Bye&) { remove_client(client.id); },
      },
      *parsed);
}

void Server::make_goalie(Client& coach, int unum) {
  if (auto done = simulator_->make_goalie(coach.side, unum, true); !done) {
    const bool is_error = done.error() == "goalie_already_exists";
    send(coach, fmt::format("({} {})", is_error ? "error" : "warning", done.error()));
    return;
  }
  const std::string change =
      fmt::format("(change_player_type {} {} goalie)", rcss::side_char(coach.side), unum);
  for (const auto& [id, client] : clients_) {
    const bool listens = client.kind == Client::Kind::Player ||
                         client.kind == Client::Kind::OnlineCoach;
    if (listens && client.version >= 16) {
      send(client, change);
    }
  }
  monitor_msg(change);
  send(coach, fmt::format("(ok change_player_type {} goalie)", unum));
}

void Server::execute_monitor(Client& client, std::string_view text) {
  auto parsed = cmd::parse_monitor_command(text);
  if (!parsed) {
    send(client, parsed.error().reply());
    return;
  }
  const bool coach_mode = world_.params.coach || world_.params.coach_w_referee;
  const auto reply = [&](std::string_view ok) {
    std::string msg;
    log::render_msg(msg, world_.time, 1, ok);
    send(client, msg);
  };
  std::visit(
      Overloaded{
          [&](const cmd::DispStart&) { kick_off(); },
          [&](const cmd::DispFoul& c) {
            const Eigen::Vector2d pos(c.x / 16.0, c.y / 16.0);
            if (c.side == 0) {
              simulator_->referee().drop_ball(pos);
            } else {
              simulator_->referee().place_ball(pos);
              simulator_->change_play_mode(c.side > 0 ? rcss::PlayMode::FreeKickL
                                                      : rcss::PlayMode::FreeKickR);
            }
          },
          [&](const cmd::DispPlayer& c) {
            const Side side = c.side > 0 ? Side::Left : Side::Right;
            if (c.unum >= 1 && c.unum <= 11 && world_.player(side, c.unum).connected) {
              simulator_->move_player(world_.player(side, c.unum),
                                      Eigen::Vector2d(c.x / 16.0, c.y / 16.0),
                                      static_cast<double>(c.angle), Eigen::Vector2d::Zero());
            }
          },
          [&](const cmd::DispDiscard& c) {
            if (c.unum >= 1 && c.unum <= 11) {
              disconnect_slot(slot_of(c.side > 0 ? Side::Left : Side::Right, c.unum));
            }
          },
          [&](const cmd::DispCard& c) {
            const Side side = c.side > 0 ? Side::Left : Side::Right;
            if (c.unum >= 1 && c.unum <= 11 && world_.player(side, c.unum).connected) {
              auto& player = world_.player(side, c.unum);
              if (c.card == cmd::Card::Yellow) {
                simulator_->referee().yellow_card(player);
              } else {
                simulator_->referee().red_card(player);
              }
            }
          },
          [&](const cmd::DispBye&) { remove_client(client.id); },
          [&](const cmd::Compression& c) { set_compression(client, c.level); },
          [&](const cmd::Start&) {
            if (coach_mode) {
              kick_off();
              reply("(ok start)");
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
          [&](const cmd::ChangeMode& c) {
            if (coach_mode) {
              simulator_->change_play_mode(c.mode);
              reply("(ok change_mode)");
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
          [&](const cmd::MoveBall& c) {
            if (coach_mode) {
              simulator_->move_ball(Eigen::Vector2d(c.x, c.y),
                                    Eigen::Vector2d(c.vx.value_or(0.0), c.vy.value_or(0.0)));
              reply("(ok move)");
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
          [&](const cmd::MovePlayer& c) {
            const auto side = side_of_team(c.team);
            if (coach_mode && side && world_.player(*side, c.unum).connected) {
              std::optional<Eigen::Vector2d> vel;
              if (c.vx && c.vy) {
                vel = Eigen::Vector2d(*c.vx, *c.vy);
              }
              simulator_->move_player(world_.player(*side, c.unum), Eigen::Vector2d(c.x, c.y),
                                      c.direction, vel);
              reply("(ok move)");
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
          [&](const cmd::Recover&) {
            if (coach_mode) {
              simulator_->recover();
              reply("(ok recover)");
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
          [&](const cmd::CheckBall&) {
            if (coach_mode) {
              reply(fmt::format("(ok check_ball {} {})", world_.time, ball_position(world_)));
            } else {
              send(client, "(error illegal_command_form)");
            }
          },
      },
      *parsed);
}

// ---------------------------------------------------------------------------
// Listeners and sending

void Server::announce(std::string_view message) {
  audio_.referee_say(world_, message, coach_listeners(), *this);
  if (text_log_) {
    text_log_->referee(world_, message);
  }
  if (world_.params.send_comms) {
    monitor_msg(fmt::format("(referee {})", message));
  }
}

void Server::play_mode_changed(rcss::PlayMode) {}

void Server::score_changed() {}

void Server::player_type_changed(Side side, int unum, int type) {
  for (const auto& [id, client] : clients_) {
    const bool own = (client.kind == Client::Kind::Player && side_of_slot(client.slot) == side) ||
                     (client.kind == Client::Kind::OnlineCoach && client.side == side);
    if (client.kind == Client::Kind::Player || client.kind == Client::Kind::OnlineCoach) {
      send(client, own ? fmt::format("(change_player_type {} {})", unum, type)
                       : fmt::format("(change_player_type {})", unum));
    }
  }
  const std::string text =
      fmt::format("(change_player_type {} {} {})", rcss::side_char(side), unum, type);
  monitor_msg(text);
}

void Server::to_player(int slot, std::string_view message) {
  if (const auto id = player_clients_[static_cast<std::size_t>(slot)]) {
    send(clients_.at(*id), message);
  }
}

void Server::to_trainer(std::string_view message) {
  if (trainer_) {
    send(clients_.at(*trainer_), message);
  }
}

void Server::to_online_coach(Side side, std::string_view message) {
  if (const auto id = online_coaches_[static_cast<std::size_t>(rcss::side_index(side))]) {
    send(clients_.at(*id), message);
  }
}

void Server::send(const Client& client, std::string_view text) {
  if (client.compression < 0) {
    network_.send(client.socket, client.endpoint, text);
    return;
  }
  std::string plain(text);
  plain.push_back('\0');
  network_.send_raw(client.socket, client.endpoint, net::compress(plain, client.compression));
}

void Server::set_compression(Client& client, int level) {
  // rcssserver answers before switching, so the reply is never compressed.
  if (level > 9) {
    return;
  }
  const std::string ok = fmt::format("(ok compression {})", level);
  if (client.kind == Client::Kind::Monitor) {
    monitor_msg_to(client, ok);
  } else {
    send(client, ok);
  }
  client.compression = level < 0 ? -1 : level;
}

void Server::monitor_msg_to(const Client& monitor, std::string_view text) {
  std::string msg;
  log::render_msg(msg, world_.time, 1, text);
  send(monitor, msg);
}

void Server::monitor_msg(std::string_view text) {
  std::string msg;
  log::render_msg(msg, world_.time, 1, text);
  send_to_monitors(msg);
}

void Server::send_to_monitors(std::string_view text) {
  for (const auto& [id, client] : clients_) {
    if (client.kind == Client::Kind::Monitor) {
      send(client, text);
    }
  }
}

}  // namespace hamr::sim::match
