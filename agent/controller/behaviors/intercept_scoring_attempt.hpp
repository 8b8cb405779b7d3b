#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <Eigen/Core>

#include <optional>

namespace hamr::agent::controller::behaviors {

// Where a goalie meets a shot: the ball's position `cycles` from now, and
// whether the goalie can have it within its catch reach by then.
struct SavePoint {
  Eigen::Vector2d ball{0.0, 0.0};
  int cycles = 0;
  bool reachable = false;
};

// Where the ball, rolling on untouched, crosses our goal line between the
// posts (plus 1 m), or nothing when it is not heading into the goal or stops
// short of it: a shot on our goal.
[[nodiscard]] std::optional<Eigen::Vector2d> goal_crossing(const BodyModel& model,
                                                           const State& state);

// InterceptScoringAttempt: the ball is on its way into our goal (its decaying
// path crosses our goal line between the posts, plus 1 m). A field player
// runs to the point of that path nearest to it (utility 0.75). The goalie
// (0.92) dashes straight at `save_point` without turning (GoalieReach's
// dash in any direction off the body): the first cycle of the ball's path,
// before it crosses the line, at which full dashes at it bring the ball
// within the catch reach less 0.1 m; when there is none, the cycle that
// leaves the smallest gap. Declines when no shot is on.
class InterceptScoringAttempt : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The goalie's point on the shot's path (above); nothing when no shot is on.
  [[nodiscard]] std::optional<SavePoint> save_point(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
