#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// BlockBallHolder (Controller skill): when an opponent has the ball within
// its kickable area, run to the point 1 m from the ball on its line to our
// goal — goal-side of the holder, in the way of his shot and his dribble,
// and where a tackle succeeds (Tackle then outvotes it). Running there
// instead of onto the ball keeps the robot between ball and goal while
// the holder moves. Utility 0.8 in our half, 0.7 beyond; declines when the
// ball is unknown, ours to kick, or no opponent controls it, and once
// within 0.3 m of the point.
class BlockBallHolder : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where to stand against a holder of the ball at `ball`.
  [[nodiscard]] static Eigen::Vector2d spot(const Eigen::Vector2d& ball);

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
