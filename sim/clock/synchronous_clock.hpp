#pragma once

#include <set>
#include <vector>

#include "sim/clock/clock.hpp"

namespace hamr::sim::clock {

// The synchronous clock (rcssserver `SyncTimer`, server::synch_mode): the
// next step is due as soon as every client expected this cycle has sent
// (done), or when `timeout` has passed since begin_cycle() — so a dead or
// stuck client delays the match by at most one timeout per cycle.
// rcssserver waits a fixed 1250 ms; we default to much less (see
// docs/simulator.md, option server::synch_timeout_ms).
//
// A minimum cycle length can be set; the server uses it while waiting for
// players to connect, where rcssserver sleeps 50 ms per cycle, so that
// connect_wait still means something when nobody is there to send (done).
// Not thread-safe.
class SynchronousClock final : public Clock {
 public:
  explicit SynchronousClock(Duration timeout);

  void begin_cycle(TimePoint now) override;
  void expect(ClientId id) override { waiting_.insert(id); }
  void done(ClientId id) override { waiting_.erase(id); }
  [[nodiscard]] bool step_due(TimePoint now) const override;
  [[nodiscard]] TimePoint wake_time() const override;

  // Every cycle from the next begin_cycle() on lasts at least `minimum`
  // (zero: no minimum).
  void set_minimum_cycle(Duration minimum) { minimum_ = minimum; }

  // Clients still awaited; after step_due() turned true by timeout, these
  // are the ones that missed the cycle.
  [[nodiscard]] std::vector<ClientId> waiting() const {
    return {waiting_.begin(), waiting_.end()};
  }

  // True when step_due(now) holds only because the timeout expired.
  [[nodiscard]] bool timed_out(TimePoint now) const {
    return !waiting_.empty() && now >= start_ + timeout_;
  }

 private:
  Duration timeout_;
  Duration minimum_{0};
  TimePoint start_{};
  std::set<ClientId> waiting_;
};

}  // namespace hamr::sim::clock
