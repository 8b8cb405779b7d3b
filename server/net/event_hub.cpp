#include "server/net/event_hub.hpp"

#include <algorithm>
#include <set>

namespace hamr::server::net {

void EventHub::subscribe(const std::string& topic, const std::shared_ptr<Subscriber>& subscriber) {
  const std::lock_guard lock(mutex_);
  auto& list = topics_[topic];
  std::erase_if(list, [](const std::weak_ptr<Subscriber>& weak) { return weak.expired(); });
  const bool present = std::any_of(list.begin(), list.end(), [&](const auto& weak) {
    return weak.lock() == subscriber;
  });
  if (!present) {
    list.push_back(subscriber);
  }
}

void EventHub::unsubscribe(const Subscriber* subscriber) {
  const std::lock_guard lock(mutex_);
  for (auto it = topics_.begin(); it != topics_.end();) {
    std::erase_if(it->second, [&](const std::weak_ptr<Subscriber>& weak) {
      const auto strong = weak.lock();
      return !strong || strong.get() == subscriber;
    });
    it = it->second.empty() ? topics_.erase(it) : std::next(it);
  }
}

std::size_t EventHub::publish(const std::string& topic, const HubMessage& message) {
  // Copy the weak pointers under the lock and deliver outside it, so a
  // subscriber's own locking never nests inside the hub's.
  std::vector<std::weak_ptr<Subscriber>> targets;
  {
    const std::lock_guard lock(mutex_);
    const auto it = topics_.find(topic);
    if (it == topics_.end()) {
      return 0;
    }
    targets = it->second;
  }
  std::size_t delivered = 0;
  for (const auto& weak : targets) {
    if (const auto subscriber = weak.lock()) {
      subscriber->deliver(message);
      ++delivered;
    }
  }
  return delivered;
}

std::size_t EventHub::subscriber_count(const std::string& topic) const {
  const std::lock_guard lock(mutex_);
  const auto it = topics_.find(topic);
  if (it == topics_.end()) {
    return 0;
  }
  return static_cast<std::size_t>(std::count_if(it->second.begin(), it->second.end(),
                                                [](const auto& weak) { return !weak.expired(); }));
}

std::vector<std::shared_ptr<Subscriber>> EventHub::live_subscribers() const {
  const std::lock_guard lock(mutex_);
  std::set<std::shared_ptr<Subscriber>> unique;
  for (const auto& [topic, list] : topics_) {
    for (const auto& weak : list) {
      if (auto strong = weak.lock()) {
        unique.insert(std::move(strong));
      }
    }
  }
  return {unique.begin(), unique.end()};
}

HubStats EventHub::stats() const {
  HubStats total;
  for (const auto& subscriber : live_subscribers()) {
    const auto one = subscriber->stats();
    ++total.subscribers;
    total.max_queued = std::max(total.max_queued, one.queued);
    total.dropped += one.dropped;
  }
  return total;
}

}  // namespace hamr::server::net
