#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <optional>

namespace hamr::agent::controller::behaviors {

// ScanField (neck channel): while the ball is within visible_distance less
// 0.5 m of us, where the server reports it whichever way we look, the head
// turns to where the players we know of were seen longest ago, so that a
// pass or a dribble is chosen on fresh positions (the field scan strong RCSS
// teams' ball holders make; elsewhere the head stays on the ball). Of seven
// neck angles across the neck's range (30° apart), the one whose view cone
// (the current width's, synch see) holds the largest sum of the ages (at
// most 20 cycles) of the known players within 40 m. Utility 0.55, above
// TurnNeckToObject; declines farther from the ball, when no cone holds a
// player seen before this cycle, or with the head within 5° of that angle.
class ScanField : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The neck angle (relative to the body) the scan wants, or nothing.
  [[nodiscard]] std::optional<double> wanted_neck(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
