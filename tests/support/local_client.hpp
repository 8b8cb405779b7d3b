#pragma once

#include <sys/socket.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hamr::test_support {

// A blocking client of hamr-sim's local transport (docs/simulator.md): an
// autobound AF_UNIX datagram socket that sends to the abstract name
// "hamr-rcss:<port>" until the server answers, then to the socket the
// answer came from, as UdpClient does over UDP. Owns its socket; not
// thread-safe.
class LocalClient {
 public:
  // Targets the local welcome name of UDP port `server_port`.
  explicit LocalClient(std::uint16_t server_port);
  ~LocalClient();
  LocalClient(const LocalClient&) = delete;
  LocalClient& operator=(const LocalClient&) = delete;

  // Sends `text` plus a NUL byte to the current server address; false when
  // nobody is bound there (ECONNREFUSED) or the send failed otherwise.
  bool send(std::string_view text);
  // Sends `bytes` exactly as given.
  bool send_raw(std::string_view bytes);

  // Waits up to `timeout` for one datagram. Its text is returned without
  // the trailing NUL; the sender becomes the server address.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  // As receive(), but the bytes exactly as they arrived.
  std::optional<std::string> receive_raw(std::chrono::milliseconds timeout);

  // Whether the server answered from another socket than its welcome name.
  bool has_dedicated_server() const;

 private:
  struct Address {
    sockaddr_storage bytes{};
    socklen_t length = 0;
    bool operator==(const Address& other) const;
  };

  int fd_ = -1;
  Address init_;
  Address server_;
};

}  // namespace hamr::test_support
