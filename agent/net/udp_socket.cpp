#include "agent/net/udp_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/time.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <utility>

namespace hamr::agent::net {
namespace {

// One slot: larger than any RCSS datagram (rcssserver's MaxMesg is 8192).
constexpr std::size_t kSlotSize = 65536;

}  // namespace

std::string_view to_string(SocketError error) {
  switch (error) {
    case SocketError::Resolve:
      return "resolve";
    case SocketError::System:
      return "system";
    case SocketError::Timeout:
      return "timeout";
    case SocketError::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

tl::expected<UdpSocket, SocketError> UdpSocket::open(const std::string& host,
                                                      std::uint16_t port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
    return tl::make_unexpected(SocketError::Resolve);
  }
  sockaddr_in init{};
  std::memcpy(&init, found->ai_addr, sizeof(init));
  ::freeaddrinfo(found);
  init.sin_port = htons(port);

  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return tl::make_unexpected(SocketError::System);
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = 0;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    ::close(fd);
    return tl::make_unexpected(SocketError::System);
  }
  return UdpSocket(fd, init);
}

UdpSocket::UdpSocket(int fd, sockaddr_in init)
    : fd_(fd), init_(init), server_(init), slots_(kBatch * kSlotSize) {}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      init_(other.init_),
      server_(other.server_),
      slots_(std::move(other.slots_)),
      lengths_(other.lengths_),
      sources_(other.sources_),
      next_(std::exchange(other.next_, 0)),
      taken_(std::exchange(other.taken_, 0)),
      receive_timeout_(other.receive_timeout_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    fd_ = std::exchange(other.fd_, -1);
    init_ = other.init_;
    server_ = other.server_;
    slots_ = std::move(other.slots_);
    lengths_ = other.lengths_;
    sources_ = other.sources_;
    next_ = std::exchange(other.next_, 0);
    taken_ = std::exchange(other.taken_, 0);
    receive_timeout_ = other.receive_timeout_;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

tl::expected<void, SocketError> UdpSocket::send(std::string_view text) {
  return send_to(text, server_);
}

tl::expected<void, SocketError> UdpSocket::send_to_init_port(std::string_view text) {
  return send_to(text, init_);
}

tl::expected<void, SocketError> UdpSocket::send_to(std::string_view text, const sockaddr_in& to) {
  std::string datagram(text);
  datagram.push_back('\0');
  const auto sent = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  if (sent < 0) {
    return tl::make_unexpected(SocketError::System);
  }
  return {};
}

bool UdpSocket::set_receive_timeout(std::chrono::milliseconds wait) {
  if (wait == receive_timeout_) {
    return true;
  }
  const timeval limit{static_cast<time_t>(wait.count() / 1000),
                      static_cast<suseconds_t>((wait.count() % 1000) * 1000)};
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof(limit)) != 0) {
    return false;
  }
  receive_timeout_ = wait;
  return true;
}

int UdpSocket::take_queued(std::chrono::milliseconds wait) {
  // Blocking: wait for the first datagram (up to SO_RCVTIMEO), then take
  // whatever else is queued without waiting; one call where a poll(2) and
  // two recvmmsg(2) were needed.
  const int flags = wait.count() > 0 ? MSG_WAITFORONE : MSG_DONTWAIT;
  std::array<mmsghdr, kBatch> headers{};
  std::array<iovec, kBatch> pieces{};
  for (std::size_t i = 0; i < kBatch; ++i) {
    pieces[i] = {slots_.data() + i * kSlotSize, kSlotSize};
    headers[i].msg_hdr.msg_iov = &pieces[i];
    headers[i].msg_hdr.msg_iovlen = 1;
    headers[i].msg_hdr.msg_name = &sources_[i];
    headers[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
  }
  const int got = ::recvmmsg(fd_, headers.data(), kBatch, flags, nullptr);
  for (int i = 0; i < got; ++i) {
    lengths_[static_cast<std::size_t>(i)] = headers[static_cast<std::size_t>(i)].msg_len;
  }
  return got;
}

tl::expected<std::string_view, SocketError> UdpSocket::receive(
    std::chrono::milliseconds timeout) {
  // Set at the first wait: a datagram already taken needs no clock.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  while (true) {
    while (next_ < taken_) {
      const std::size_t slot = next_++;
      if (sources_[slot].sin_addr.s_addr != init_.sin_addr.s_addr) {
        continue;
      }
      server_ = sources_[slot];
      std::string_view text(slots_.data() + slot * kSlotSize, lengths_[slot]);
      while (!text.empty() && text.back() == '\0') {
        text.remove_suffix(1);
      }
      return text;
    }
    next_ = taken_ = 0;
    const auto now = std::chrono::steady_clock::now();
    if (!deadline) {
      deadline = now + timeout;
    }
    // Rounded up, so that a first wait is `timeout` itself.
    const auto left = std::max(std::chrono::milliseconds(0),
                               std::chrono::ceil<std::chrono::milliseconds>(*deadline - now));
    // Blocks in the kernel until a datagram or the deadline: no busy polling.
    // The option is set only when the wait changes (the robot loop always
    // waits as long).
    if (left.count() > 0 && !set_receive_timeout(left)) {
      return tl::make_unexpected(SocketError::System);
    }
    const int got = take_queued(left);
    if (got > 0) {
      taken_ = static_cast<std::size_t>(got);
      continue;
    }
    if (got < 0 && errno == EINTR) {
      // A signal (SIGTERM) woke us: let the caller look at its flags.
      return tl::make_unexpected(SocketError::Interrupted);
    }
    if (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && left.count() > 0) {
      // ECONNREFUSED and friends from an earlier send: the next datagram
      // may still come, so wait on until the deadline.
      continue;
    }
    // Nothing came within the wait.
    return tl::make_unexpected(SocketError::Timeout);
  }
}

std::uint16_t UdpSocket::server_port() const { return ntohs(server_.sin_port); }

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in local{};
  socklen_t size = sizeof(local);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size) != 0) {
    return 0;
  }
  return ntohs(local.sin_port);
}

}  // namespace hamr::agent::net
