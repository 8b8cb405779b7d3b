#include "agent/controller/arbiters/priority.hpp"

#include "agent/controller/arbiters/winner_take_all.hpp"

namespace hamr::agent::controller::arbiters {

Arbitration Priority::arbitrate(std::span<const Ballot> ballots) const {
  return winner_take_all(ballots, [](const Ballot& ballot) { return ballot.priority; });
}

}  // namespace hamr::agent::controller::arbiters
