#include "server/net/session_registry.hpp"

#include <vector>

namespace hamr::server::net {

SessionRegistry::Id SessionRegistry::add(const std::shared_ptr<Closable>& session) {
  bool stopping = false;
  Id id = 0;
  {
    const std::lock_guard lock(mutex_);
    id = next_id_++;
    sessions_.emplace(id, session);
    stopping = stopping_;
  }
  if (stopping) {
    session->shutdown();
  }
  return id;
}

void SessionRegistry::remove(Id id) {
  const std::lock_guard lock(mutex_);
  sessions_.erase(id);
  if (sessions_.empty()) {
    empty_.notify_all();
  }
}

void SessionRegistry::shutdown_all() {
  // Sessions are told outside the lock: shutdown() only posts, but a session
  // that ends at once deregisters, which takes the lock.
  std::vector<std::shared_ptr<Closable>> live;
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    for (const auto& [id, weak] : sessions_) {
      if (auto strong = weak.lock()) {
        live.push_back(std::move(strong));
      }
    }
  }
  for (const auto& session : live) {
    session->shutdown();
  }
}

bool SessionRegistry::stopping() const {
  const std::lock_guard lock(mutex_);
  return stopping_;
}

bool SessionRegistry::wait_empty(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return empty_.wait_for(lock, timeout, [this] { return sessions_.empty(); });
}

}  // namespace hamr::server::net
