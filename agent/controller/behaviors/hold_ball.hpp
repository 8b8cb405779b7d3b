#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <optional>

namespace hamr::agent::controller::behaviors {

// HoldBall keeps the ball.
// - The goalie, after a catch, while our free kick lasts and the ball is at
//   its feet: turns the body upfield (0°) to prepare the kick-out instead of
//   kicking at once. Utility 0.5 while facing more than 10° off upfield;
//   declines once facing upfield (then the kick-out behaviors take over).
// - A field player in play-on with an opponent within 4 m of the ball:
//   kicks the ball to the spot of its kickable area next cycle (rings at
//   45%, 65% and 85% of the kickable area around where it drifts to, 16
//   directions) farthest beyond every opponent's reach next cycle (his
//   kickable area after drifting and one full dash); utility 0.28, below a
//   safe pass or dribble and above freezing the ball, so it keeps the ball
//   shielded while team-mates get free. Declines when every spot is within
//   an opponent's reach.
class HoldBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The spot a field player would keep the ball at, and by how much it is
  // out of the nearest opponent's reach next cycle; nothing when none is.
  struct Keep {
    Eigen::Vector2d spot{0.0, 0.0};
    double margin = 0.0;
  };
  [[nodiscard]] std::optional<Keep> keep_spot(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
