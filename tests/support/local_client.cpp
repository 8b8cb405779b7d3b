#include "tests/support/local_client.hpp"
#include "rcss/local_address.hpp"

#include <poll.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace hamr::test_support {

LocalClient::LocalClient(std::uint16_t server_port)
    : fd_(::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
  const auto autobind = rcss::local_autobind_address();
  if (fd_ < 0 || ::bind(fd_, autobind.data(), autobind.length) != 0) {
    throw std::runtime_error("cannot open a local datagram socket");
  }
  const auto welcome = rcss::local_welcome_address(server_port);
  std::memcpy(&init_.bytes, &welcome.address, sizeof(welcome.address));
  init_.length = welcome.length;
  server_ = init_;
}

LocalClient::~LocalClient() { ::close(fd_); }

bool LocalClient::Address::operator==(const Address& other) const {
  return length == other.length && std::memcmp(&bytes, &other.bytes, length) == 0;
}

bool LocalClient::send(std::string_view text) {
  std::string bytes(text);
  bytes.push_back('\0');
  return send_raw(bytes);
}

bool LocalClient::send_raw(std::string_view bytes) {
  return ::sendto(fd_, bytes.data(), bytes.size(), 0,
                  reinterpret_cast<const sockaddr*>(&server_.bytes),
                  server_.length) == static_cast<ssize_t>(bytes.size());
}

std::optional<std::string> LocalClient::receive(std::chrono::milliseconds timeout) {
  auto text = receive_raw(timeout);
  while (text && !text->empty() && text->back() == '\0') {
    text->pop_back();
  }
  return text;
}

std::optional<std::string> LocalClient::receive_raw(std::chrono::milliseconds timeout) {
  // poll(2) bounds the blocking receive; a client of a test must never hang.
  pollfd descriptor{fd_, POLLIN, 0};
  if (::poll(&descriptor, 1, static_cast<int>(timeout.count())) <= 0) {
    return std::nullopt;
  }
  std::array<char, 8192> buffer{};
  Address from;
  from.length = sizeof(from.bytes);
  const auto got = ::recvfrom(fd_, buffer.data(), buffer.size(), 0,
                              reinterpret_cast<sockaddr*>(&from.bytes), &from.length);
  if (got < 0) {
    return std::nullopt;
  }
  server_ = from;
  return std::string(buffer.data(), static_cast<std::size_t>(got));
}

bool LocalClient::has_dedicated_server() const { return !(server_ == init_); }

}  // namespace hamr::test_support
