#include "sim/net/network.hpp"

#include <utility>

#include <fmt/format.h>

namespace hamr::sim::net {

Network::Network(std::string bind_address)
    : bind_address_(std::move(bind_address)), work_(boost::asio::make_work_guard(io_)) {}

Network::~Network() {
  flush();
  for (auto& [id, port] : sockets_) {
    for (const auto& socket : {port.udp, port.local}) {
      if (socket) {
        socket->close();
      }
    }
  }
  sockets_.clear();
  work_.reset();
  // Let the aborted receives complete so their handlers release the sockets.
  io_.restart();
  io_.poll();
}

tl::expected<SocketId, std::string> Network::open(std::uint16_t port) {
  const SocketId id = next_id_;
  auto socket = DatagramSocket::open_udp(io_, datagram_io_, bind_address_, port, id, inbox_);
  if (!socket) {
    return tl::make_unexpected(socket.error());
  }
  ++next_id_;
  sockets_.emplace(id, Port{std::move(*socket), nullptr});
  return id;
}

tl::expected<SocketId, std::string> Network::open_for(const Endpoint& peer) {
  if (!is_local(peer)) {
    return open(0);
  }
  const SocketId id = next_id_;
  auto socket = DatagramSocket::open_local(io_, datagram_io_, local_autobind_address(), id, inbox_);
  if (!socket) {
    return tl::make_unexpected("cannot open a local socket: " + socket.error());
  }
  ++next_id_;
  sockets_.emplace(id, Port{nullptr, std::move(*socket)});
  return id;
}

tl::expected<void, std::string> Network::add_local_name(SocketId socket) {
  const auto it = sockets_.find(socket);
  if (it == sockets_.end() || !it->second.udp || it->second.local) {
    return tl::make_unexpected(fmt::format("socket {} is no UDP port without a local name", socket));
  }
  const std::uint16_t port = it->second.udp->local_port();
  auto local =
      DatagramSocket::open_local(io_, datagram_io_, local_welcome_name(port), socket, inbox_);
  if (!local) {
    return tl::make_unexpected(
        fmt::format("cannot bind the local socket hamr-rcss:{}: {}", port, local.error()));
  }
  it->second.local = std::move(*local);
  return {};
}

std::uint16_t Network::local_port(SocketId socket) const {
  const auto it = sockets_.find(socket);
  return it == sockets_.end() || !it->second.udp ? 0 : it->second.udp->local_port();
}

void Network::connect(SocketId socket, const Endpoint& peer) {
  if (const auto it = sockets_.find(socket); it != sockets_.end()) {
    if (const auto& serving = it->second.serving(peer)) {
      serving->connect(peer);
    }
  }
}

void Network::send(SocketId socket, const Endpoint& to, std::string_view text) {
  if (auto* queue = queue_on(socket, to)) {
    queue->send(to, text);
  }
}

void Network::send_raw(SocketId socket, const Endpoint& to, std::string_view bytes) {
  if (auto* queue = queue_on(socket, to)) {
    queue->send_raw(to, bytes);
  }
}

DatagramSocket* Network::queue_on(SocketId socket, const Endpoint& to) {
  const auto it = sockets_.find(socket);
  if (it == sockets_.end()) {
    return nullptr;
  }
  const std::shared_ptr<DatagramSocket>& serving = it->second.serving(to);
  if (!serving) {
    return nullptr;
  }
  const auto [route, fresh] = queued_routes_.try_emplace(to, serving.get());
  if (!fresh && route->second != serving.get()) {
    // `to` still has datagrams queued on another socket: they go first.
    route->second->flush();
    route->second = serving.get();
  }
  if (!serving->has_queued()) {
    queued_sockets_.push_back(serving);
  }
  return serving.get();
}

void Network::flush() {
  for (const auto& socket : queued_sockets_) {
    socket->flush();
  }
  queued_sockets_.clear();
  queued_routes_.clear();
}

void Network::close(SocketId socket) {
  const auto it = sockets_.find(socket);
  if (it != sockets_.end()) {
    for (const auto& serving : {it->second.udp, it->second.local}) {
      if (serving) {
        serving->close();
      }
    }
    sockets_.erase(it);
  }
}

std::vector<Datagram> Network::wait(clock::TimePoint deadline) {
  flush();
  if (inbox_.empty()) {
    if (io_.stopped()) {
      io_.restart();
    }
    // One handler (or the deadline) ends the sleep; then collect whatever
    // else is already readable without sleeping again.
    io_.run_one_until(deadline);
  }
  return poll();
}

std::vector<Datagram> Network::poll() {
  flush();
  if (io_.stopped()) {
    io_.restart();
  }
  io_.poll();
  return take();
}

std::vector<Datagram> Network::take() {
  std::vector<Datagram> out(std::make_move_iterator(inbox_.begin()),
                            std::make_move_iterator(inbox_.end()));
  inbox_.clear();
  return out;
}

}  // namespace hamr::sim::net
