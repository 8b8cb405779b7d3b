#pragma once

#include <cstddef>
#include <cstdint>

#include "server/net/hub_message.hpp"

namespace hamr::server::net {

// A subscriber's queue as last observed: messages waiting (including the one
// being written) and messages dropped because the client read too slowly.
struct SubscriberStats {
  std::size_t queued = 0;
  std::uint64_t dropped = 0;
};

// The receiving end of EventHub topics (a WebSocketSession). The hub holds
// subscribers by weak pointer only.
// Thread-safety: deliver() and stats() are called from any thread, possibly
// concurrently; implementations must neither block on the network nor throw.
class Subscriber {
 public:
  Subscriber() = default;
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;
  virtual ~Subscriber() = default;

  // Queues `message` for sending; never blocks; bounded (drops, counted).
  virtual void deliver(const HubMessage& message) = 0;

  [[nodiscard]] virtual SubscriberStats stats() const = 0;
};

}  // namespace hamr::server::net
