#pragma once

#include "sim/clock/time_source.hpp"

namespace hamr::sim::clock {

// Identifies one client a synchronous clock waits for (the server uses its
// session id). Opaque to the clock.
using ClientId = int;

// Decides when the next simulation step happens (rcssserver `Timer`). The
// server's loop is
//
//   clock.begin_cycle(now);                 // just after a step's messages
//   [synchronous: expect(id) for each client sent (think)]
//   while (!clock.step_due(now)) { wait for traffic until clock.wake_time(); }
//   step;
//
// and it reports `(done)` through done(id). Clocks never sleep themselves:
// the server sleeps in its socket wait, bounded by wake_time(). Not
// thread-safe: the server's loop thread owns its clock.
class Clock {
 public:
  virtual ~Clock() = default;

  // Starts the wait for the next step; `now` is the current time. Clears
  // every expectation of the previous cycle.
  virtual void begin_cycle(TimePoint now) = 0;

  // Synchronous clocks wait for `id`'s (done) before the next step; the
  // real-time clock ignores this.
  virtual void expect(ClientId id) = 0;

  // `id` sent (done) (or disconnected): stop waiting for it this cycle.
  virtual void done(ClientId id) = 0;

  // True when the next step is due at `now`.
  [[nodiscard]] virtual bool step_due(TimePoint now) const = 0;

  // The latest moment the server may wait for traffic before asking
  // step_due() again.
  [[nodiscard]] virtual TimePoint wake_time() const = 0;
};

}  // namespace hamr::sim::clock
