#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// TurnWithBallTo: turns the body to a direction (degrees, team frame) while
// keeping the ball: first a short kick that puts the ball in that direction
// next to us, then turns once the ball lies within 30° of it. Utility 0.2;
// declines when the body is already within 10° of the direction or the ball
// is not kickable.
class TurnWithBallTo : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_direction(double degrees) { direction_ = degrees; }

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::optional<double> direction_;
};

}  // namespace hamr::agent::controller::behaviors
