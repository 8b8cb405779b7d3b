#pragma once

#include <chrono>

namespace hamr::agent::telemetry {

// When the robot loop's once-a-cycle Telemetry::flush() wakes the writer.
// A wake costs a futex call and two context switches; at hamr-sim's
// synchronous pace (a cycle every few milliseconds) waking once a cycle
// cost more than writing the lines. So a flush wakes the writer only when
// `interval` has passed since the last wake (the first flush always does);
// the events in between wait for a later flush. At real-time pace (a cycle
// every 100 ms) every flush is due. Works on the times it is given, so
// tests pass explicit ones. A plain value type, not synchronized.
class FlushPolicy {
 public:
  using Clock = std::chrono::steady_clock;

  explicit FlushPolicy(std::chrono::milliseconds interval) : interval_(interval) {}

  // Whether a flush at `now` wakes the writer.
  [[nodiscard]] bool due(Clock::time_point now) const {
    return !woken_ || now - last_wake_ >= interval_;
  }

  // When the next wake is due: the first at once, then `interval` after
  // the last. The writer wakes by itself then for events a flush left
  // (Telemetry), so none waits longer than the interval.
  [[nodiscard]] Clock::time_point next_due() const {
    return woken_ ? last_wake_ + interval_ : Clock::time_point{};
  }

  // Records that the writer was woken at `now`.
  void woke(Clock::time_point now) {
    woken_ = true;
    last_wake_ = now;
  }

 private:
  std::chrono::milliseconds interval_;
  bool woken_ = false;
  Clock::time_point last_wake_{};
};

}  // namespace hamr::agent::telemetry
