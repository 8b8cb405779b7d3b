#include "agent/controller/arbiters/command_fusion.hpp"

#include <algorithm>

namespace hamr::agent::controller::arbiters {

namespace {

// Ranks `a` before `b`: higher priority first, then insertion order.
bool ranks_before(const Ballot& a, const Ballot& b) {
  if (a.priority != b.priority) {
    return a.priority > b.priority;
  }
  return a.order < b.order;
}

}  // namespace

Arbitration CommandFusion::arbitrate(std::span<const Ballot> ballots) const {
  Arbitration result;
  std::array<const Ballot*, kChannelCount> winners{};
  for (const Ballot& ballot : ballots) {
    for (const Channel channel : kChannels) {
      const Ballot*& winner = winners[channel_index(channel)];
      if (ballot.vote.action.has(channel) && (winner == nullptr || ranks_before(ballot, *winner))) {
        winner = &ballot;
      }
    }
  }
  for (const Channel channel : kChannels) {
    const Ballot* winner = winners[channel_index(channel)];
    if (winner != nullptr) {
      result.vote.action.take(channel, winner->vote.action);
      result.vote.utility = std::max(result.vote.utility, winner->utility);
      result.sources[channel_index(channel)] = winner->behavior;
    }
  }
  return result;
}

}  // namespace hamr::agent::controller::arbiters
