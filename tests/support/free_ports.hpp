#pragma once

#include <cstdint>

namespace hamr::test_support {

// A base of `count` consecutive loopback UDP ports free right now, found
// from an ephemeral port the kernel handed out (tests never use fixed
// ports); 0 when none was found after 50 tries. The ports are released
// again, so another process may take one before the caller binds it.
[[nodiscard]] std::uint16_t free_udp_base(int count);

}  // namespace hamr::test_support
