#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// BlockBallHolder (Controller skill): when an opponent has the ball within
// its kickable area, run to the point 1 m from the ball on its line to our
// goal — goal-side of the holder, in the way of his shot and his dribble,
// and where a tackle succeeds (Tackle then outvotes it). The point is
// taken where the ball will be when we get there: the holder carries it
// on at his velocity for the cycles we need (at most 5; a dribbler left
// the robot trailing a spot that had moved on). Standing there, it turns
// to face the ball, so that the ball is in front, in tackle reach.
// Utility 0.8 in our half, 0.7 beyond; declines when the ball is unknown,
// ours to kick, or no opponent controls it, and once within 0.3 m of the
// point facing the ball (within 15°).
class BlockBallHolder : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where to stand against a holder of the ball at `ball`.
  [[nodiscard]] static Eigen::Vector2d spot(const Eigen::Vector2d& ball);
  // The spot against a holder running at `holder_velocity`, anticipated by
  // the cycles we need to get there (at most 5).
  [[nodiscard]] Eigen::Vector2d target(const State& state, const Eigen::Vector2d& holder_velocity) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
