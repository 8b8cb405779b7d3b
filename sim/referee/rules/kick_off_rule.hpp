#pragma once

#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// With forbid_kick_off_offside, keeps both teams in their own half during
// before_kick_off and kick_off (x = ∓player_size at a kick-off, random
// positions before it) and the side not kicking off out of the centre
// circle (rcssserver OffsideRef::analyse / placePlayersInTheirField).
class KickOffRule final : public Rule {
 public:
  void analyse(Referee& referee) override;
};

}  // namespace hamr::sim::referee::rules
