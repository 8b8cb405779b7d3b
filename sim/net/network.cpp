#include "sim/net/network.hpp"

#include <utility>

namespace hamr::sim::net {

Network::Network(std::string bind_address)
    : bind_address_(std::move(bind_address)), work_(boost::asio::make_work_guard(io_)) {}

Network::~Network() {
  flush();
  for (auto& [id, socket] : sockets_) {
    socket->close();
  }
  sockets_.clear();
  work_.reset();
  // Let the aborted receives complete so their handlers release the sockets.
  io_.restart();
  io_.poll();
}

tl::expected<SocketId, std::string> Network::open(std::uint16_t port) {
  const SocketId id = next_id_;
  auto socket = UdpSocket::open(io_, datagram_io_, bind_address_, port, id, inbox_);
  if (!socket) {
    return tl::make_unexpected(socket.error());
  }
  ++next_id_;
  sockets_.emplace(id, std::move(*socket));
  return id;
}

std::uint16_t Network::local_port(SocketId socket) const {
  const auto it = sockets_.find(socket);
  return it == sockets_.end() ? 0 : it->second->local_port();
}

void Network::connect(SocketId socket, const Endpoint& peer) {
  if (const auto it = sockets_.find(socket); it != sockets_.end()) {
    it->second->connect(peer);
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

UdpSocket* Network::queue_on(SocketId socket, const Endpoint& to) {
  const auto it = sockets_.find(socket);
  if (it == sockets_.end()) {
    return nullptr;
  }
  const auto [route, fresh] = queued_routes_.try_emplace(to, socket);
  if (!fresh && route->second != socket) {
    // `to` still has datagrams queued on another socket: they go first.
    if (const auto other = sockets_.find(route->second); other != sockets_.end()) {
      other->second->flush();
    }
    route->second = socket;
  }
  if (!it->second->has_queued()) {
    queued_sockets_.push_back(socket);
  }
  return it->second.get();
}

void Network::flush() {
  for (const SocketId id : queued_sockets_) {
    if (const auto it = sockets_.find(id); it != sockets_.end()) {
      it->second->flush();
    }
  }
  queued_sockets_.clear();
  queued_routes_.clear();
}

void Network::close(SocketId socket) {
  const auto it = sockets_.find(socket);
  if (it != sockets_.end()) {
    it->second->close();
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
