#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "server/net/hub_message.hpp"
#include "server/net/subscriber.hpp"

namespace hamr::server::net {

// Totals over the live subscribers: how many, the deepest queue, the sum of
// their drops.
struct HubStats {
  std::size_t subscribers = 0;
  std::size_t max_queued = 0;
  std::uint64_t dropped = 0;
};

// Fans published messages out to the subscribers of a topic (Beast's
// chat-multi shared_state). Topics are opaque strings chosen by the
// application (e.g. "match/7"); kAllTopic is the conventional name for "every
// match". The hub does not copy a message to kAllTopic by itself: the
// application publishes to each topic it means, and a subscriber of two
// topics receives a message published to both twice.
// Ownership: subscribers are held by weak pointer and pruned once expired;
// the application owns the hub and keeps it alive longer than the Server.
// Thread-safety: every member may be called from any thread. publish()
// locks, copies the weak pointers, unlocks, then delivers, so a slow
// subscriber never holds the lock and delivery may run concurrently.
class EventHub {
 public:
  static constexpr std::string_view kAllTopic = "all";

  EventHub() = default;
  EventHub(const EventHub&) = delete;
  EventHub& operator=(const EventHub&) = delete;

  // Adds `subscriber` to `topic` (no effect if it is already there).
  void subscribe(const std::string& topic, const std::shared_ptr<Subscriber>& subscriber);

  // Removes `subscriber` from every topic.
  void unsubscribe(const Subscriber* subscriber);

  // Delivers `message` to every live subscriber of `topic`; returns how many.
  std::size_t publish(const std::string& topic, const HubMessage& message);

  // Live subscribers of `topic`.
  [[nodiscard]] std::size_t subscriber_count(const std::string& topic) const;

  // Stats over every distinct live subscriber.
  [[nodiscard]] HubStats stats() const;

 private:
  [[nodiscard]] std::vector<std::shared_ptr<Subscriber>> live_subscribers() const;

  mutable std::mutex mutex_;
  std::map<std::string, std::vector<std::weak_ptr<Subscriber>>, std::less<>> topics_;
};

}  // namespace hamr::server::net
