#pragma once

#include "agent/controller/arbiter.hpp"

namespace hamr::agent::controller::arbiters {

// Utility fusion by actuator group: on each channel the claim with the
// highest weighted utility wins (ties to the candidate added first), so the
// merged action may combine several behaviors. The composite's utility is
// the highest utility among contributors. Stateless.
class UtilityFusion final : public Arbiter {
 public:
  [[nodiscard]] Arbitration arbitrate(std::span<const Ballot> ballots) const override;
  [[nodiscard]] std::string_view name() const override { return "UtilityFusion"; }
};

}  // namespace hamr::agent::controller::arbiters
