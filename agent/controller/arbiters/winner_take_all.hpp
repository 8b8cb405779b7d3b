#pragma once

#include <span>

#include "agent/controller/arbiter.hpp"

namespace hamr::agent::controller::arbiters {

// The shared core of the winner-take-all arbiters: the ballot with the
// highest `key(ballot)` wins (equal keys go to the lower `order`, the
// candidate added first) and its whole vote is taken, every channel it
// claims credited to it. No ballots give the empty arbitration.
template <typename Key>
[[nodiscard]] Arbitration winner_take_all(std::span<const Ballot> ballots, Key key) {
  const Ballot* best = nullptr;
  for (const Ballot& ballot : ballots) {
    if (best == nullptr || key(ballot) > key(*best) ||
        (key(ballot) == key(*best) && ballot.order < best->order)) {
      best = &ballot;
    }
  }
  Arbitration result;
  if (best == nullptr) {
    return result;
  }
  result.vote = Vote{best->vote.action, best->utility};
  for (const Channel channel : kChannels) {
    if (best->vote.action.has(channel)) {
      result.sources[channel_index(channel)] = best->behavior;
    }
  }
  return result;
}

}  // namespace hamr::agent::controller::arbiters
