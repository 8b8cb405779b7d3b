#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>

#include <boost/asio/io_context.hpp>

namespace hamr::test_support {

// Waits on real events for the tests; each timeout is a failure guard only.

// Runs `io` until `done()` holds (checked between handlers, at least every
// 20 ms); false when `timeout` passed first.
[[nodiscard]] bool run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                             std::chrono::milliseconds timeout = std::chrono::seconds(20));

// True when process `pid` is gone (or a zombie) within `timeout`: waits on
// a pidfd of it; a pid that no longer exists counts as gone.
[[nodiscard]] bool gone_within(pid_t pid, std::chrono::milliseconds timeout);

}  // namespace hamr::test_support
