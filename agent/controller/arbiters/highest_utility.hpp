#pragma once

#include "agent/controller/arbiter.hpp"

namespace hamr::agent::controller::arbiters {

// Winner-take-all by utility (the thesis' soccer arbiter): the whole action
// of the candidate with the highest weighted utility; ties go to the
// candidate added first. The composite's utility is the winner's. Stateless.
class HighestUtility final : public Arbiter {
 public:
  [[nodiscard]] Arbitration arbitrate(std::span<const Ballot> ballots) const override;
  [[nodiscard]] std::string_view name() const override { return "HighestUtility"; }
};

}  // namespace hamr::agent::controller::arbiters
