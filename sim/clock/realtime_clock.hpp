#pragma once

#include "sim/clock/clock.hpp"

namespace hamr::sim::clock {

// The real-time clock (rcssserver `StandardTimer`): one step every
// `interval` (simulator_step × slow_down_factor), on a fixed grid that
// starts at the first begin_cycle(). A late step is taken at once and the
// grid points it overran are dropped rather than replayed, so a slow cycle
// never causes a burst of catch-up steps. Not thread-safe.
class RealtimeClock final : public Clock {
 public:
  explicit RealtimeClock(Duration interval);

  void begin_cycle(TimePoint now) override;
  void expect(ClientId) override {}
  void done(ClientId) override {}
  [[nodiscard]] bool step_due(TimePoint now) const override { return now >= next_; }
  [[nodiscard]] TimePoint wake_time() const override { return next_; }

  // Grid points dropped so far because a cycle overran.
  [[nodiscard]] long dropped_cycles() const { return dropped_; }

 private:
  Duration interval_;
  bool started_ = false;
  TimePoint epoch_{};
  TimePoint next_{};
  long dropped_ = 0;
};

}  // namespace hamr::sim::clock
