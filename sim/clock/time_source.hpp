#pragma once

#include <chrono>

namespace hamr::sim::clock {

using Duration = std::chrono::steady_clock::duration;
using TimePoint = std::chrono::steady_clock::time_point;

// Where a clock reads the current time from. The server passes the steady
// clock; tests pass a fake they advance by hand, so no test ever sleeps.
// Implementations must be safe to call from the server's one thread only.
class TimeSource {
 public:
  virtual ~TimeSource() = default;
  virtual TimePoint now() const = 0;
};

// The process's monotonic clock (std::chrono::steady_clock). Stateless and
// thread-safe.
class SteadyTimeSource final : public TimeSource {
 public:
  TimePoint now() const override { return std::chrono::steady_clock::now(); }
};

}  // namespace hamr::sim::clock
