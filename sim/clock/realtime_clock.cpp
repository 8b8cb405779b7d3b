#include "sim/clock/realtime_clock.hpp"

#include <algorithm>

namespace hamr::sim::clock {

RealtimeClock::RealtimeClock(Duration interval) : interval_(std::max(interval, Duration{1})) {}

void RealtimeClock::begin_cycle(TimePoint now) {
  if (!started_) {
    started_ = true;
    epoch_ = now;
    next_ = now + interval_;
    return;
  }
  // The next grid point strictly after `now`; every point in between was
  // overrun by the last cycle and is dropped.
  const auto elapsed = now - epoch_;
  const auto next = epoch_ + (elapsed / interval_ + 1) * interval_;
  dropped_ += static_cast<long>((next - next_) / interval_) - 1;
  next_ = next;
}

}  // namespace hamr::sim::clock
