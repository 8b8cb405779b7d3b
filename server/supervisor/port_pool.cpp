#include "server/supervisor/port_pool.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <utility>

namespace hamr::server::supervisor {

namespace {

// True when a UDP socket can bind 127.0.0.1:`port` right now.
bool bindable(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return false;
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

PortLease::PortLease(PortLease&& other) noexcept
    : pool_(std::exchange(other.pool_, nullptr)), base_(other.base_) {}

PortLease& PortLease::operator=(PortLease&& other) noexcept {
  if (this != &other) {
    release();
    pool_ = std::exchange(other.pool_, nullptr);
    base_ = other.base_;
  }
  return *this;
}

PortLease::~PortLease() { release(); }

void PortLease::release() {
  if (pool_ != nullptr) {
    std::exchange(pool_, nullptr)->release(base_);
  }
}

PortPool::PortPool(std::uint16_t base, int blocks) : base_(base), blocks_(blocks) {}

tl::expected<PortLease, PortPoolError> PortPool::lease() {
  std::lock_guard lock(mutex_);
  for (int tried = 0; tried < blocks_; ++tried) {
    const int block = (next_ + tried) % blocks_;
    const long first = static_cast<long>(base_) + 3L * block;
    if (first + 2 > 65535) {
      continue;
    }
    const auto port = static_cast<std::uint16_t>(first);
    if (leased_.contains(port)) {
      continue;
    }
    if (!bindable(port) || !bindable(static_cast<std::uint16_t>(port + 1)) ||
        !bindable(static_cast<std::uint16_t>(port + 2))) {
      continue;
    }
    leased_.insert(port);
    next_ = (block + 1) % blocks_;
    return PortLease(this, port);
  }
  return tl::unexpected(PortPoolError{"no free port block among " + std::to_string(blocks_) +
                                      " from port " + std::to_string(base_)});
}

int PortPool::leased() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(leased_.size());
}

void PortPool::release(std::uint16_t base) {
  std::lock_guard lock(mutex_);
  leased_.erase(base);
}

}  // namespace hamr::server::supervisor
