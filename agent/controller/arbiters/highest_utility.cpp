#include "agent/controller/arbiters/highest_utility.hpp"

#include "agent/controller/arbiters/winner_take_all.hpp"

namespace hamr::agent::controller::arbiters {

Arbitration HighestUtility::arbitrate(std::span<const Ballot> ballots) const {
  return winner_take_all(ballots, [](const Ballot& ballot) { return ballot.utility; });
}

}  // namespace hamr::agent::controller::arbiters
