#pragma once

#include "agent/controller/channel.hpp"
#include "agent/controller/vote.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace hamr::agent::controller {

class Behavior;

// One candidate's vote as an arbiter sees it. `utility` is already weighted
// by the composite (weight × behavior utility) and positive; `order` is the
// candidate's insertion index in its composite, the last tie-breaker.
struct Ballot {
  const Behavior* behavior = nullptr;
  Vote vote;
  double utility = 0.0;
  int priority = 0;
  std::size_t order = 0;
};

// An arbiter's decision: the merged vote and, per channel, the behavior
// whose command was taken (nullptr where no one claimed the channel).
struct Arbitration {
  Vote vote;
  std::array<const Behavior*, kChannelCount> sources{};

  [[nodiscard]] const Behavior* source(Channel channel) const { return sources[channel_index(channel)]; }
};

// The arbitration strategy a Composite is built with. Arbiters are
// stateless and const; one instance may serve any number of composites and
// threads. Every arbiter is deterministic: equal keys are resolved by the
// lower `order` (the candidate added first).
class Arbiter {
 public:
  virtual ~Arbiter() = default;

  // Merges `ballots` (only proposing candidates, in insertion order; may be
  // empty) into one decision. An empty input gives the empty vote.
  [[nodiscard]] virtual Arbitration arbitrate(std::span<const Ballot> ballots) const = 0;
  // The arbiter's class name, e.g. "HighestUtility".
  [[nodiscard]] virtual std::string_view name() const = 0;
};

}  // namespace hamr::agent::controller
