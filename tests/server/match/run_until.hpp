#pragma once

#include <chrono>
#include <functional>

#include <boost/asio/io_context.hpp>

namespace hamr::server::match::testing {

// Runs `io` until `done()` holds; false when `timeout` passed first (a
// failure guard only: the tests wait on real events).
inline bool run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                      std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    io.restart();
    io.run_one_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace hamr::server::match::testing
