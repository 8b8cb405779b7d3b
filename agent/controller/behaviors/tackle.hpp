#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// Tackle: takes the ball off an opponent who has it under control (within
// his kickable area) when we cannot kick it ourselves. Success probability
// as rcssserver's Player::tackle: 1 − ((|x|/d)^e + (|y|/tackle_width)^e)
// for the ball at (x, y) in body coordinates, d = tackle_dist ahead or
// tackle_back_dist behind, e = tackle_exponent. Tackles towards the
// opponents' goal with utility 0.85·p when p ≥ 0.5; declines otherwise.
class Tackle : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The tackle success probability for the ball where it is now.
  [[nodiscard]] double success_probability(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
