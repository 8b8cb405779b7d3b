#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// CatchBall (goalie only): during play on, with the ball inside our penalty
// area and within the catch reach (GoalieReach: the catchable rectangle
// turned towards the ball reaches √(l² + (w/2)²), 1.3 m for the default
// type, less a 0.05 m margin), catches in the direction that puts the ball
// inside the rectangle (straight at it within the catchable length, else
// turned so that it lies at the far end). Utility 1.0, above every other
// behavior; declines otherwise, and for catch_ban_cycle cycles after it
// proposed a catch: the server refuses every catch in that time (a catch
// that missed bans the next ones), and each refused one would cost the
// goalie the cycle's dash. It declines a back pass too
// (WorldState::catch_is_back_pass: a team-mate kicked the ball last), unless
// the ball is on its way into our goal (goal_crossing) out of our kickable
// area (within it the ball is kicked away).
class CatchBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  int last_catch_cycle_ = -1000;
};

}  // namespace hamr::agent::controller::behaviors
