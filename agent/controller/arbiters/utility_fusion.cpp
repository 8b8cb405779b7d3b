#include "agent/controller/arbiters/utility_fusion.hpp"

#include <algorithm>

namespace hamr::agent::controller::arbiters {

Arbitration UtilityFusion::arbitrate(std::span<const Ballot> ballots) const {
  Arbitration result;
  std::array<const Ballot*, kChannelCount> winners{};
  for (const Ballot& ballot : ballots) {
    for (const Channel channel : kChannels) {
      const Ballot*& winner = winners[channel_index(channel)];
      if (ballot.vote.action.has(channel) &&
          (winner == nullptr || ballot.utility > winner->utility ||
           (ballot.utility == winner->utility && ballot.order < winner->order))) {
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
