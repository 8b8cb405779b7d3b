#pragma once

#include "agent/controller/arbiter.hpp"

namespace hamr::agent::controller::arbiters {

// Winner-take-all by priority (subsumption): the whole action of the
// proposing candidate with the highest priority, ties to the one added
// first; utility does not matter beyond being positive. The composite's
// utility is the winner's. Stateless.
class Priority final : public Arbiter {
 public:
  [[nodiscard]] Arbitration arbitrate(std::span<const Ballot> ballots) const override;
  [[nodiscard]] std::string_view name() const override { return "Priority"; }
};

}  // namespace hamr::agent::controller::arbiters
