#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// BlockBallHolder (Controller skill): when an opponent controls the ball
// (within his kickable area, or a dribble: rolling away from him within
// 3 m — declining then let the dribbler run past), run to the point 1 m
// from the ball on its line to our goal — goal-side of the holder, in the
// way of his shot and his dribble, and where a tackle succeeds (Tackle
// then outvotes it). The holder is taken to dribble along that line, at
// our goal centre, at 0.8 m a cycle; the robot runs to his spot at the
// first cycle n (up to 20) at which it can be there in n cycles, or, when
// it cannot be at any in time, the one it misses by the fewest cycles (the
// way across his line), never nearer our goal than 11 m (the penalty mark:
// from there he shoots). With the old aim — his spot where his seen
// velocity, a third of a running player's ground a cycle, had him in at
// most 5 cycles — a dribbler ran past the robot beside him (issue 15).
// It aims within 15% of the distance (a spot that moves with the ball does
// not make it turn every cycle), and standing there turns to face the
// ball, so that the ball is in front, in tackle reach. Utility 0.8 in our
// half, 0.7 beyond; declines when the ball is unknown, ours to kick, or no
// opponent controls it, and once within 0.3 m of the point facing the
// ball (within 15°).
class BlockBallHolder : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where to stand against a holder of the ball at `ball`.
  [[nodiscard]] static Eigen::Vector2d spot(const Eigen::Vector2d& ball);
  // The opponent who controls the ball: the nearest, when it is within his
  // kickable area or rolling away from him within 3 m (a dribble); 0 if none.
  [[nodiscard]] int holder(const State& state) const;
  // Where to run against the holder of the ball (above).
  [[nodiscard]] Eigen::Vector2d target(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
