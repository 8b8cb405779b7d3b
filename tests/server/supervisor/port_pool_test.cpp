#include "server/supervisor/port_pool.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>

#include <gtest/gtest.h>

namespace hamr::server::supervisor {
namespace {

// A UDP socket bound to 127.0.0.1:port (0: any free port), closed on exit.
class BoundSocket {
 public:
  explicit BoundSocket(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
    socklen_t size = sizeof address;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
  }
  ~BoundSocket() { ::close(fd_); }
  BoundSocket(const BoundSocket&) = delete;
  BoundSocket& operator=(const BoundSocket&) = delete;
  bool bound() const { return bound_; }
  std::uint16_t port() const { return port_; }

 private:
  int fd_;
  bool bound_ = false;
  std::uint16_t port_ = 0;
};

// A base with `count` free consecutive ports right now, found from an
// ephemeral port the kernel handed out (tests never use fixed ports).
std::uint16_t free_base(int count) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::uint16_t base = BoundSocket(0).port();
    if (base + count > 65535) {
      continue;
    }
    bool all = true;
    for (int i = 0; i < count && all; ++i) {
      all = BoundSocket(static_cast<std::uint16_t>(base + i)).bound();
    }
    if (all) {
      return base;
    }
  }
  return 0;
}

TEST(PortPoolTest, LeasesDistinctBlocksUntilExhausted) {
  const std::uint16_t base = free_base(6);
  ASSERT_NE(base, 0);
  PortPool pool(base, 2);
  auto first = pool.lease();
  auto second = pool.lease();
  ASSERT_TRUE(first);
  ASSERT_TRUE(second);
  EXPECT_NE(first->player(), second->player());
  for (const auto* lease : {&*first, &*second}) {
    EXPECT_TRUE(lease->player() == base || lease->player() == base + 3);
    EXPECT_EQ(lease->trainer(), lease->player() + 1);
    EXPECT_EQ(lease->coach(), lease->player() + 2);
  }
  EXPECT_EQ(pool.leased(), 2);
  EXPECT_FALSE(pool.lease());
}

TEST(PortPoolTest, ALeaseReturnsItsBlockWhenDestroyed) {
  const std::uint16_t base = free_base(3);
  ASSERT_NE(base, 0);
  PortPool pool(base, 1);
  {
    auto lease = pool.lease();
    ASSERT_TRUE(lease);
    EXPECT_FALSE(pool.lease());
    PortLease moved = std::move(*lease);
    EXPECT_FALSE(lease->valid());
    EXPECT_TRUE(moved.valid());
    EXPECT_EQ(pool.leased(), 1);
  }
  EXPECT_EQ(pool.leased(), 0);
  auto again = pool.lease();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->player(), base);
}

TEST(PortPoolTest, SkipsABlockWhosePortsAreTaken) {
  const std::uint16_t base = free_base(6);
  ASSERT_NE(base, 0);
  BoundSocket squatter(static_cast<std::uint16_t>(base + 2));
  ASSERT_TRUE(squatter.bound());
  PortPool pool(base, 2);
  auto lease = pool.lease();
  ASSERT_TRUE(lease);
  EXPECT_EQ(lease->player(), base + 3);
  EXPECT_FALSE(pool.lease());
}

}  // namespace
}  // namespace hamr::server::supervisor
