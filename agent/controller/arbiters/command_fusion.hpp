#pragma once

#include "agent/controller/arbiter.hpp"

namespace hamr::agent::controller::arbiters {

// Command fusion by channel: candidates are ranked by priority (then
// insertion order) and each channel takes the command of the first-ranked
// candidate that claims it, so a lower-ranked behavior can still fill a
// channel the higher ones leave free (e.g. turn_neck beside a kick). The
// composite's utility is the highest utility among contributors. Stateless.
class CommandFusion final : public Arbiter {
 public:
  [[nodiscard]] Arbitration arbitrate(std::span<const Ballot> ballots) const override;
  [[nodiscard]] std::string_view name() const override { return "CommandFusion"; }
};

}  // namespace hamr::agent::controller::arbiters
