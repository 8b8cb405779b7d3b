#include "agent/controller/arbiters/priority.hpp"

namespace hamr::agent::controller::arbiters {

Arbitration Priority::arbitrate(std::span<const Ballot> ballots) const {
  const Ballot* best = nullptr;
  for (const Ballot& ballot : ballots) {
    if (best == nullptr || ballot.priority > best->priority ||
        (ballot.priority == best->priority && ballot.order < best->order)) {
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
