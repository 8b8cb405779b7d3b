#include "rcss/local_address.hpp"

#include <cstddef>
#include <cstring>

#include <fmt/format.h>

namespace hamr::rcss {

std::string local_welcome_name(std::uint16_t port) { return fmt::format("hamr-rcss:{}", port); }

LocalAddress local_welcome_address(std::uint16_t port) {
  LocalAddress local;
  local.address.sun_family = AF_UNIX;
  const std::string name = local_welcome_name(port);
  std::memcpy(local.address.sun_path + 1, name.data(), name.size());
  local.length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
  return local;
}

LocalAddress local_autobind_address() {
  LocalAddress local;
  local.address.sun_family = AF_UNIX;
  local.length = sizeof(sa_family_t);
  return local;
}

}  // namespace hamr::rcss
