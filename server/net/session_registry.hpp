#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>

namespace hamr::server::net {

// A connection that the Server can ask to wind down (HttpSession,
// WebSocketSession). shutdown() may be called from any thread; it must post
// the real work to the session's own strand and return at once.
class Closable {
 public:
  Closable() = default;
  Closable(const Closable&) = delete;
  Closable& operator=(const Closable&) = delete;
  virtual ~Closable() = default;

  virtual void shutdown() = 0;
};

// The live sessions of one Server, so stop() can wind them down and wait
// until they are gone. Sessions register on start and deregister in their
// destructor; the registry holds them by weak pointer only.
// Thread-safety: every member may be called from any thread.
class SessionRegistry {
 public:
  using Id = std::uint64_t;

  // Registers `session`. Once shutdown_all() has run, the session is told to
  // shut down right away, so a connection accepted during stop() ends too.
  Id add(const std::shared_ptr<Closable>& session);

  // Deregisters; wakes wait_empty() when the last session goes.
  void remove(Id id);

  // Calls shutdown() on every live session and on every later add().
  void shutdown_all();

  // Whether shutdown_all() has run.
  [[nodiscard]] bool stopping() const;

  // Waits until no session is registered or `timeout` passed; true if empty.
  [[nodiscard]] bool wait_empty(std::chrono::milliseconds timeout);

 private:
  mutable std::mutex mutex_;
  std::condition_variable empty_;
  std::map<Id, std::weak_ptr<Closable>> sessions_;
  Id next_id_ = 1;
  bool stopping_ = false;
};

}  // namespace hamr::server::net
