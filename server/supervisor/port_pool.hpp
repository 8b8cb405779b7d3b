#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <tl/expected.hpp>

namespace hamr::server::supervisor {

class PortPool;

// Three consecutive UDP ports leased for one match: players (and monitors),
// trainer (offline coach) and online coaches. Returns them to the pool when
// destroyed. Move-only; must not outlive its pool.
class PortLease {
 public:
  PortLease() = default;
  PortLease(PortLease&& other) noexcept;
  PortLease& operator=(PortLease&& other) noexcept;
  PortLease(const PortLease&) = delete;
  PortLease& operator=(const PortLease&) = delete;
  ~PortLease();

  bool valid() const { return pool_ != nullptr; }
  std::uint16_t player() const { return base_; }
  std::uint16_t trainer() const { return static_cast<std::uint16_t>(base_ + 1); }
  std::uint16_t coach() const { return static_cast<std::uint16_t>(base_ + 2); }

 private:
  friend class PortPool;
  PortLease(PortPool* pool, std::uint16_t base) : pool_(pool), base_(base) {}
  void release();

  PortPool* pool_ = nullptr;
  std::uint16_t base_ = 0;
};

// Why no block could be leased.
struct PortPoolError {
  std::string message;
};

// Hands out blocks of three consecutive UDP ports from `base`, `base+3`, …
// (`blocks` blocks). A free block whose ports cannot all be bound on
// 127.0.0.1 right now (another program holds one) is skipped.
//
// Thread-safety: lease() and the leases' release are safe from any thread.
class PortPool {
 public:
  PortPool(std::uint16_t base, int blocks);
  PortPool(const PortPool&) = delete;
  PortPool& operator=(const PortPool&) = delete;

  // A free, bindable block, or an error when every block is leased or
  // unbindable.
  [[nodiscard]] tl::expected<PortLease, PortPoolError> lease();

  // Blocks currently leased.
  int leased() const;

 private:
  friend class PortLease;
  void release(std::uint16_t base);

  std::uint16_t base_;
  int blocks_;
  mutable std::mutex mutex_;
  std::set<std::uint16_t> leased_;
  // Where the next search starts, so a just-released block (whose ports
  // the finished server may still hold) is not the first one tried.
  int next_ = 0;
};

}  // namespace hamr::server::supervisor
