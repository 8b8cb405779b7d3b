#include "sim/clock/synchronous_clock.hpp"

namespace hamr::sim::clock {

SynchronousClock::SynchronousClock(Duration timeout) : timeout_(timeout) {}

void SynchronousClock::begin_cycle(TimePoint now) {
  start_ = now;
  waiting_.clear();
}

bool SynchronousClock::step_due(TimePoint now) const {
  if (now >= start_ + timeout_) {
    return true;
  }
  return waiting_.empty() && now >= start_ + minimum_;
}

TimePoint SynchronousClock::wake_time() const {
  if (waiting_.empty()) {
    return start_ + minimum_;
  }
  return start_ + timeout_;
}

}  // namespace hamr::sim::clock
