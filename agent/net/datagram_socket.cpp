#include "agent/net/datagram_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "rcss/local_address.hpp"

namespace hamr::agent::net {
namespace {

// One slot: larger than any RCSS datagram (rcssserver's MaxMesg is 8192).
constexpr std::size_t kSlotSize = 65536;

// Where sun_path starts: an AF_UNIX address of this length is unnamed
// (bind(2) with it autobinds).
constexpr socklen_t kUnnamedLength = offsetof(sockaddr_un, sun_path);

// An IPv4 address held in a sockaddr_storage.
sockaddr_in as_inet(const sockaddr_storage& storage) {
  sockaddr_in address{};
  std::memcpy(&address, &storage, sizeof(address));
  return address;
}

}  // namespace

std::string_view to_string(SocketError error) {
  switch (error) {
    case SocketError::Resolve:
      return "resolve";
    case SocketError::System:
      return "system";
    case SocketError::Refused:
      return "refused";
    case SocketError::Timeout:
      return "timeout";
    case SocketError::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string_view to_string(Transport transport) {
  switch (transport) {
    case Transport::Udp:
      return "udp";
    case Transport::Local:
      return "local";
  }
  return "unknown";
}

tl::expected<Transport, std::string> parse_transport(std::string_view name) {
  if (name == "udp") {
    return Transport::Udp;
  }
  if (name == "local") {
    return Transport::Local;
  }
  return tl::make_unexpected(fmt::format("unknown transport '{}' (udp or local)", name));
}

std::string welcome_address(Transport transport, const std::string& host, std::uint16_t port) {
  if (transport == Transport::Local) {
    return fmt::format("@{}", rcss::local_welcome_name(port));
  }
  return fmt::format("{}:{}", host, port);
}

tl::expected<DatagramSocket, SocketError> DatagramSocket::open(Transport transport,
                                                               const std::string& host,
                                                               std::uint16_t port) {
  Address init;
  if (transport == Transport::Udp) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
      return tl::make_unexpected(SocketError::Resolve);
    }
    sockaddr_in address{};
    std::memcpy(&address, found->ai_addr, sizeof(address));
    ::freeaddrinfo(found);
    address.sin_port = htons(port);
    std::memcpy(&init.storage, &address, sizeof(address));
    init.length = sizeof(address);
  } else {
    const auto welcome = rcss::local_welcome_address(port);
    std::memcpy(&init.storage, &welcome.address, sizeof(welcome.address));
    init.length = welcome.length;
  }

  const int family = transport == Transport::Udp ? AF_INET : AF_UNIX;
  const int fd = ::socket(family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return tl::make_unexpected(SocketError::System);
  }
  int bound = -1;
  if (transport == Transport::Udp) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_ANY);
    local.sin_port = 0;
    bound = ::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof(local));
  } else {
    // Autobind: the kernel names the socket (five hex digits in the
    // abstract namespace), so the server can answer us.
    const auto autobind = rcss::local_autobind_address();
    bound = ::bind(fd, autobind.data(), autobind.length);
  }
  if (bound != 0) {
    ::close(fd);
    return tl::make_unexpected(SocketError::System);
  }
  return DatagramSocket(fd, transport, init, port);
}

DatagramSocket::DatagramSocket(int fd, Transport transport, Address init,
                               std::uint16_t welcome_port)
    : fd_(fd),
      transport_(transport),
      welcome_port_(welcome_port),
      init_(init),
      server_(init),
      slots_(kBatch * kSlotSize) {}

DatagramSocket::DatagramSocket(DatagramSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      transport_(other.transport_),
      welcome_port_(other.welcome_port_),
      init_(other.init_),
      server_(other.server_),
      slots_(std::move(other.slots_)),
      lengths_(other.lengths_),
      sources_(other.sources_),
      next_(std::exchange(other.next_, 0)),
      taken_(std::exchange(other.taken_, 0)),
      receive_timeout_(other.receive_timeout_) {}

DatagramSocket& DatagramSocket::operator=(DatagramSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    fd_ = std::exchange(other.fd_, -1);
    transport_ = other.transport_;
    welcome_port_ = other.welcome_port_;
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

DatagramSocket::~DatagramSocket() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

tl::expected<void, SocketError> DatagramSocket::send(std::string_view text) {
  return send_to(text, server_);
}

tl::expected<void, SocketError> DatagramSocket::send_to_init_port(std::string_view text) {
  return send_to(text, init_);
}

tl::expected<void, SocketError> DatagramSocket::send_to(std::string_view text, const Address& to) {
  std::string datagram(text);
  datagram.push_back('\0');
  const auto sent = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to.storage), to.length);
  if (sent < 0) {
    return tl::make_unexpected(errno == ECONNREFUSED ? SocketError::Refused
                                                     : SocketError::System);
  }
  return {};
}

bool DatagramSocket::from_server(const Address& source) const {
  if (transport_ == Transport::Local) {
    return source.storage.ss_family == AF_UNIX && source.length > kUnnamedLength;
  }
  return source.length >= sizeof(sockaddr_in) && source.storage.ss_family == AF_INET &&
         as_inet(source.storage).sin_addr.s_addr == as_inet(init_.storage).sin_addr.s_addr;
}

bool DatagramSocket::set_receive_timeout(std::chrono::milliseconds wait) {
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

int DatagramSocket::take_queued(std::chrono::milliseconds wait) {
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
    headers[i].msg_hdr.msg_name = &sources_[i].storage;
    headers[i].msg_hdr.msg_namelen = sizeof(sockaddr_storage);
  }
  const int got = ::recvmmsg(fd_, headers.data(), kBatch, flags, nullptr);
  for (int i = 0; i < got; ++i) {
    const auto& header = headers[static_cast<std::size_t>(i)];
    lengths_[static_cast<std::size_t>(i)] = header.msg_len;
    sources_[static_cast<std::size_t>(i)].length = header.msg_hdr.msg_namelen;
  }
  return got;
}

tl::expected<std::string_view, SocketError> DatagramSocket::receive(
    std::chrono::milliseconds timeout) {
  // Set at the first wait: a datagram already taken needs no clock.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  while (true) {
    while (next_ < taken_) {
      const std::size_t slot = next_++;
      if (!from_server(sources_[slot])) {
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

std::uint16_t DatagramSocket::server_port() const {
  if (transport_ == Transport::Local) {
    return welcome_port_;
  }
  return ntohs(as_inet(server_.storage).sin_port);
}

std::uint16_t DatagramSocket::local_port() const {
  if (transport_ == Transport::Local) {
    return 0;
  }
  sockaddr_in local{};
  socklen_t size = sizeof(local);
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size) != 0) {
    return 0;
  }
  return ntohs(local.sin_port);
}

std::string DatagramSocket::server_address() const {
  if (transport_ == Transport::Udp) {
    const sockaddr_in address = as_inet(server_.storage);
    char host[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &address.sin_addr, host, sizeof(host));
    return fmt::format("{}:{}", host, ntohs(address.sin_port));
  }
  sockaddr_un address{};
  std::memcpy(&address, &server_.storage, sizeof(address));
  // sun_path[0] is the abstract namespace's NUL; the name is the rest.
  const std::size_t size = server_.length > kUnnamedLength + 1
                               ? static_cast<std::size_t>(server_.length - kUnnamedLength - 1)
                               : 0;
  std::string shown = "@";
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = static_cast<unsigned char>(address.sun_path[1 + i]);
    if (byte >= 0x20 && byte < 0x7f) {
      shown.push_back(static_cast<char>(byte));
    } else {
      shown += fmt::format("\\x{:02x}", byte);
    }
  }
  return shown;
}

}  // namespace hamr::agent::net
